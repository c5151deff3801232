// eslam_harris_score: the Harris corner score of the FAST Detection block
// (paper Fig. 4) on the 7x7 window ORB-SLAM uses, streaming (docs/spec.md, 3).
//
// Job:        windows arrive in raster order: the 9x9 image window centred on
//             (x, y), pixel (dx, dy), dx, dy in -4..4, at bits
//             [8 * ((dy + 4) * 9 + dx + 4) +: 8]. For each window the module
//             takes the Sobel gradients Ix, Iy of the 7 pixels of column x + 3
//             (rows y-3..y+3), their products and column sums, and keeps the
//             last 7 column sums of the row, so the output for the window
//             centred on (x, y) is the score at (x, y):
//               a = (sum Ix^2) >> 11, b = (sum Iy^2) >> 11, c = (sum Ix Iy) >>> 11
//               score = a b - c^2 - ((41 (a + b)^2) >> 10)
//             over the 7x7 window centred on (x, y). in_row_start_i marks the
//             first window of a row and clears the column history; full_o says
//             the columns x-3..x+3 were all seen in this row (from the 7th
//             window of a row on); otherwise score_o is not meaningful.
// Latency:    6 cycles (gradients, products, column sums, box sums, products
//             of the shifted sums, score; each registered).
// Throughput: one window per cycle; 21 11x11 and 4 16x16 multipliers.
// Stalls:     the pipeline holds while out_valid_o && !out_ready_i;
//             in_ready_o = !out_valid_o || out_ready_i.
module eslam_harris_score (
  input  logic               clk_i,
  input  logic               rst_ni,

  input  logic               in_valid_i,
  output logic               in_ready_o,
  input  logic [647:0]       win_i,
  input  logic               in_row_start_i,

  output logic               out_valid_o,
  input  logic               out_ready_i,
  output logic signed [31:0] score_o,
  output logic               full_o
);

  localparam int Stages = 6;

  logic               advance;
  logic [Stages-1:0]  valid_q;
  logic [4:0]         row_start_q;   // travels with the data; used at stage 4

  // Stage 1: gradients of the 7 pixels of column x + 3, rows y-3..y+3.
  logic [76:0]        ix_d, ix_q, iy_d, iy_q;    // 7 x 11-bit signed, row r at [11*r +: 11]
  // Stage 2: products.
  logic [153:0]       xx_d, xx_q, yy_d, yy_q, xy_d, xy_q;  // 7 x 22-bit signed
  // Stage 3: column sums.
  logic signed [24:0] cxx_d, cxx_q, cyy_d, cyy_q, cxy_d, cxy_q;
  // Stage 4: the last 7 column sums of the row and their box sums.
  logic [174:0]       hxx_q, hyy_q, hxy_q;     // 7 x 25-bit, newest at [24:0]
  logic [174:0]       hxx_d, hyy_d, hxy_d;
  logic [2:0]         count_d, count_q;        // columns seen in this row, saturating at 7
  logic signed [27:0] sxx_d, sxx_q, syy_d, syy_q, sxy_d, sxy_q;
  logic               full_s4_q;
  // Stage 5: shifted sums and their products.
  logic signed [33:0] ab_d, ab_q, cc_d, cc_q;
  logic [37:0]        ktr2_d, ktr2_q;
  logic               full_s5_q;
  // Stage 6: the score.
  logic signed [31:0] score_d, score_q;
  logic               full_q;
  logic               unused_bits;

  assign advance    = !valid_q[Stages-1] || out_ready_i;
  assign in_ready_o = advance;

  function automatic logic signed [10:0] px(input logic [647:0] w, input int dx, input int dy);
    px = 11'({3'b000, w[8 * ((dy + 4) * 9 + dx + 4) +: 8]});
  endfunction

  always_comb begin
    for (int r = 0; r < 7; r++) begin
      int dy;
      dy = r - 3;
      // Ix at (3, dy): Sobel on columns 2 and 4; Iy: rows dy - 1 and dy + 1.
      ix_d[11*r +: 11] = (px(win_i, 4, dy - 1) - px(win_i, 2, dy - 1)) +
                         ((px(win_i, 4, dy) - px(win_i, 2, dy)) <<< 1) +
                         (px(win_i, 4, dy + 1) - px(win_i, 2, dy + 1));
      iy_d[11*r +: 11] = (px(win_i, 2, dy + 1) - px(win_i, 2, dy - 1)) +
                         ((px(win_i, 3, dy + 1) - px(win_i, 3, dy - 1)) <<< 1) +
                         (px(win_i, 4, dy + 1) - px(win_i, 4, dy - 1));
    end
  end

  always_comb begin
    for (int r = 0; r < 7; r++) begin
      logic signed [21:0] gx, gy;
      gx = 22'($signed(ix_q[11*r +: 11]));
      gy = 22'($signed(iy_q[11*r +: 11]));
      xx_d[22*r +: 22] = gx * gx;
      yy_d[22*r +: 22] = gy * gy;
      xy_d[22*r +: 22] = gx * gy;
    end
  end

  always_comb begin
    cxx_d = '0;
    cyy_d = '0;
    cxy_d = '0;
    for (int r = 0; r < 7; r++) begin
      cxx_d = cxx_d + 25'($signed(xx_q[22*r +: 22]));
      cyy_d = cyy_d + 25'($signed(yy_q[22*r +: 22]));
      cxy_d = cxy_d + 25'($signed(xy_q[22*r +: 22]));
    end
  end

  // Stage 4: shift the newest column in; the box sum is over the 7 held columns.
  always_comb begin
    hxx_d   = {hxx_q[149:0], cxx_q};
    hyy_d   = {hyy_q[149:0], cyy_q};
    hxy_d   = {hxy_q[149:0], cxy_q};
    count_d = row_start_q[2] ? 3'd1 : (count_q == 3'd7 ? 3'd7 : count_q + 3'd1);
    sxx_d   = '0;
    syy_d   = '0;
    sxy_d   = '0;
    for (int c = 0; c < 7; c++) begin
      sxx_d = sxx_d + 28'($signed(hxx_d[25*c +: 25]));
      syy_d = syy_d + 28'($signed(hyy_d[25*c +: 25]));
      sxy_d = sxy_d + 28'($signed(hxy_d[25*c +: 25]));
    end
  end

  // Stage 5: a, b, c and the three products.
  always_comb begin
    logic signed [27:0] a, b, c;
    logic signed [33:0] tr;
    logic [37:0]        tr2;
    a      = sxx_q >>> eslam_pkg::HARRIS_SHIFT;
    b      = syy_q >>> eslam_pkg::HARRIS_SHIFT;
    c      = sxy_q >>> eslam_pkg::HARRIS_SHIFT;
    ab_d   = 34'(a) * 34'(b);
    cc_d   = 34'(c) * 34'(c);
    tr     = 34'(a) + 34'(b);
    tr2    = 38'(tr) * 38'(tr);
    ktr2_d = 38'(tr2 * 38'(eslam_pkg::HARRIS_K_Q10));
  end

  // Stage 6: the score (fits 32 bits: docs/spec.md, 3).
  always_comb begin
    logic signed [38:0] s;
    s           = 39'(ab_q) - 39'(cc_q) - 39'({1'b0, ktr2_q} >> 10);
    score_d     = s[31:0];
    unused_bits = ^{s[38:32], row_start_q[4], hxx_q[174:150], hyy_q[174:150], hxy_q[174:150]};
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
      count_q <= 3'd0;
    end else if (advance) begin
      valid_q <= {valid_q[Stages-2:0], in_valid_i};
      if (valid_q[2]) begin
        count_q <= count_d;
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (advance) begin
      row_start_q <= {row_start_q[3:0], in_row_start_i};
      ix_q        <= ix_d;
      iy_q        <= iy_d;
      xx_q        <= xx_d;
      yy_q        <= yy_d;
      xy_q        <= xy_d;
      cxx_q       <= cxx_d;
      cyy_q       <= cyy_d;
      cxy_q       <= cxy_d;
      if (valid_q[2]) begin
        hxx_q <= hxx_d;
        hyy_q <= hyy_d;
        hxy_q <= hxy_d;
      end
      sxx_q       <= sxx_d;
      syy_q       <= syy_d;
      sxy_q       <= sxy_d;
      full_s4_q   <= count_d == 3'd7;
      ab_q        <= ab_d;
      cc_q        <= cc_d;
      ktr2_q      <= ktr2_d;
      full_s5_q   <= full_s4_q;
      score_q     <= score_d;
      full_q      <= full_s5_q;
    end
  end

  assign out_valid_o = valid_q[Stages-1];
  assign score_o     = score_q;
  assign full_o      = full_q;

`ifndef SYNTHESIS
  a_out_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_valid_o && !out_ready_i |=> out_valid_o && $stable({score_o, full_o}));
`endif

endmodule
