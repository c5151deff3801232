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
// Latency:    13 cycles, each stage registered: gradients; the gradients
//             again (the DSP's A register: from a register that follows an
//             add, Yosys packs the add into the DSP's pre-adder, whose input
//             needs 2.4 ns before the clock: issue 16); products (the
//             DSP's M register) and again (its P register, so that no add is
//             packed behind a product in the same cycle); column sums (an
//             eslam_sum_tree, 2 stages); box sums over the 7 held columns (2
//             stages); the response from the box sums (eslam_harris_response,
//             5 stages: a, b, c and a + b; their products (M, P);
//             41 (a + b)^2 by shift-add and ab - c^2; the score).
// Throughput: one window per cycle; 21 11x11 and 3 17x17/18x18 multipliers.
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

  localparam int Stages = 13;

  logic               advance;
  logic [Stages-1:0]  valid_q;
  logic [Stages-1:0]  row_start_q;   // travels with the data; used at the box sums

  // Stages 1-2: gradients of the 7 pixels of column x + 3, rows y-3..y+3.
  logic [76:0]        ix_d, ix_q, ix2_q, iy_d, iy_q, iy2_q;  // 7 x 11-bit signed, row r at [11*r +: 11]
  // Stages 3-4: products, twice registered.
  logic [153:0]       xx_d, xx_q, xx2_q, yy_d, yy_q, yy2_q, xy_d, xy_q, xy2_q;  // 7 x 22-bit signed
  // Stages 5-6: column sums.
  logic signed [24:0] cxx, cyy, cxy;
  // Stages 7-8: the last 7 column sums of the row and their box sums.
  logic [174:0]       hxx_q, hyy_q, hxy_q;     // 7 x 25-bit, newest at [24:0]
  logic [174:0]       hxx_d, hyy_d, hxy_d;
  logic [2:0]         count_d, count_q;        // columns seen in this row, saturating at 7
  logic signed [27:0] sxx, syy, sxy;
  // Stages 9-13: the score (eslam_harris_response).
  logic signed [31:0] score;
  logic [6:0]         full_q;                  // full_q[i]: stage i + 7 (counted at the box sums)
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
      gx = 22'($signed(ix2_q[11*r +: 11]));
      gy = 22'($signed(iy2_q[11*r +: 11]));
      xx_d[22*r +: 22] = gx * gx;
      yy_d[22*r +: 22] = gy * gy;
      xy_d[22*r +: 22] = gx * gy;
    end
  end

  // Stages 5-6: the column sums of the 7 products.
  eslam_sum_tree #(.N(7), .InW(22), .OutW(25)) u_cxx (
    .clk_i, .en_i(advance), .terms_i(xx2_q), .sum_o(cxx)
  );
  eslam_sum_tree #(.N(7), .InW(22), .OutW(25)) u_cyy (
    .clk_i, .en_i(advance), .terms_i(yy2_q), .sum_o(cyy)
  );
  eslam_sum_tree #(.N(7), .InW(22), .OutW(25)) u_cxy (
    .clk_i, .en_i(advance), .terms_i(xy2_q), .sum_o(cxy)
  );

  // Stages 7-8: shift the newest column in; the box sum is over the 7 held columns.
  always_comb begin
    hxx_d   = {hxx_q[149:0], cxx};
    hyy_d   = {hyy_q[149:0], cyy};
    hxy_d   = {hxy_q[149:0], cxy};
    count_d = row_start_q[5] ? 3'd1 : (count_q == 3'd7 ? 3'd7 : count_q + 3'd1);
  end

  eslam_sum_tree #(.N(7), .InW(25), .OutW(28)) u_sxx (
    .clk_i, .en_i(advance), .terms_i(hxx_d), .sum_o(sxx)
  );
  eslam_sum_tree #(.N(7), .InW(25), .OutW(28)) u_syy (
    .clk_i, .en_i(advance), .terms_i(hyy_d), .sum_o(syy)
  );
  eslam_sum_tree #(.N(7), .InW(25), .OutW(28)) u_sxy (
    .clk_i, .en_i(advance), .terms_i(hxy_d), .sum_o(sxy)
  );

  eslam_harris_response u_response (
    .clk_i, .en_i(advance), .sxx_i(sxx), .syy_i(syy), .sxy_i(sxy), .score_o(score)
  );

  assign unused_bits = ^{row_start_q[Stages-1:6], hxx_q[174:150], hyy_q[174:150], hxy_q[174:150]};

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
      count_q <= 3'd0;
    end else if (advance) begin
      valid_q <= {valid_q[Stages-2:0], in_valid_i};
      if (valid_q[5]) begin
        count_q <= count_d;
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (advance) begin
      row_start_q <= {row_start_q[Stages-2:0], in_row_start_i};
      ix_q        <= ix_d;
      iy_q        <= iy_d;
      ix2_q       <= ix_q;
      iy2_q       <= iy_q;
      xx_q        <= xx_d;
      yy_q        <= yy_d;
      xy_q        <= xy_d;
      xx2_q       <= xx_q;
      yy2_q       <= yy_q;
      xy2_q       <= xy_q;
      if (valid_q[5]) begin
        hxx_q <= hxx_d;
        hyy_q <= hyy_d;
        hxy_q <= hxy_d;
      end
      full_q      <= {full_q[5:0], count_d == 3'd7};
    end
  end

  assign out_valid_o = valid_q[Stages-1];
  assign score_o     = score;
  assign full_o      = full_q[6];

`ifndef SYNTHESIS
  a_out_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_valid_o && !out_ready_i |=> out_valid_o && $stable({score_o, full_o}));
`endif

endmodule
