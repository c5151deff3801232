// eslam_orientation_moments: the moments of Orientation Computing (paper
// section 3.1): m10 = sum dx S(p + d), m01 = sum dy S(p + d) over the circular
// patch dx^2 + dy^2 <= 15^2 of the smoothed image (docs/spec.md, 6), for every
// pixel, at one window per clock.
//
// Job:        takes the 31x31 windows of eslam_window_buffer #(.Size(31),
//             .EmitPartial(1)): every column of every full row, in order, with
//             row_start_i on column 0 and full_i when the window is inside.
//             Row r of the patch (dy = r - 15, half-width u = ORIENT_HALF_WIDTH)
//             keeps a sliding sum R_r and a sliding first moment X_r:
//               R_r += S(x + u) - S(x - u - 1)
//               X_r += u S(x + u) + (u + 1) S(x - u - 1) - R_r(old)
//             with pixels left of the row start counted as 0 (the older window
//             columns still hold the previous row). The entering pixel is
//             window column dx = u; the leaving one dx = -u - 1, which for the
//             centre row (u = 15) has left the window: it is kept from the
//             previous window. Then m01 = sum_r dy R_r, m10 = sum_r X_r.
//             Window pixel (dx, dy) at [8 * ((dy + 15) * 31 + dx + 15) +: 8].
// Latency:    3 cycles (pixels gathered, state updated, sums).
// Throughput: one window per cycle.
// Stalls:     the pipeline holds while out_valid_o && !out_ready_i;
//             in_ready_o = !out_valid_o || out_ready_i. The row state
//             advances only with an accepted window.
module eslam_orientation_moments #(
  parameter int CoordW = 11
) (
  input  logic               clk_i,
  input  logic               rst_ni,

  input  logic               in_valid_i,
  output logic               in_ready_o,
  input  logic [7687:0]      win_i,
  input  logic               row_start_i,   // column 0 of a row
  input  logic               full_i,        // the window is inside the image
  input  logic [CoordW-1:0]  col_i,         // the column that came in (centre + 15)
  input  logic [CoordW-1:0]  y_i,           // centre row

  output logic               out_valid_o,
  input  logic               out_ready_i,
  output logic signed [21:0] m10_o,
  output logic signed [21:0] m01_o,
  output logic               full_o,        // moments are meaningful
  output logic [CoordW-1:0]  x_o,           // centre
  output logic [CoordW-1:0]  y_o
);

  localparam int Rows = 31;

  logic              advance;
  logic [2:0]        valid_q;

  // Stage 1: the entering and leaving pixel of every row (0 left of the row).
  logic [247:0]      in_d, in_q, out_d, out_q;     // row r at [8*r +: 8]
  logic              row_start_q, full1_q, full2_q, full3_q;
  logic [CoordW-1:0] x1_q, y1_q, x2c_q, y2c_q, x3_q, y3_q;
  logic [7:0]        left_q;                       // centre row, dx = -15, previous window

  // Stage 2: the row state and its new values.
  // R_r < 31 * 255 at [13*r +: 13]; X_r, |X_r| < 2 * 120 * 255, at [18*r +: 18].
  // The state after the window now in stage 2 is what stage 3 sums.
  logic [402:0]      r_d, r_q;
  logic [557:0]      xm_d, xm_q;

  // Stage 3: the sums.
  logic signed [21:0] m10_d, m10_q, m01_d, m01_q;

  assign advance    = !valid_q[2] || out_ready_i;
  assign in_ready_o = advance;

  function automatic int half_width(input int dy);
    int d;
    d = (dy < 0) ? -dy : dy;
    half_width = 32'(eslam_pkg::ORIENT_HALF_WIDTH[4*d +: 4]);
  endfunction

  always_comb begin
    logic signed [CoordW+1:0] centre;
    centre = $signed({2'b00, col_i}) - (CoordW+2)'(15);
    for (int r = 0; r < Rows; r++) begin
      int u;
      u = half_width(r - 15);
      // Entering: column centre + u, present when centre + u >= 0.
      in_d[8*r +: 8]  = (centre + (CoordW+2)'(u) >= 0) ? win_i[8 * (r * 31 + 15 + u) +: 8] : 8'd0;
      // Leaving: column centre - u - 1, present when it is >= 0.
      if (u == 15) begin
        out_d[8*r +: 8] = (centre - (CoordW+2)'(16) >= 0) ? left_q : 8'd0;
      end else begin
        out_d[8*r +: 8] = (centre - (CoordW+2)'(u + 1) >= 0) ? win_i[8 * (r * 31 + 14 - u) +: 8] : 8'd0;
      end
    end
  end

  always_comb begin
    for (int r = 0; r < Rows; r++) begin
      int u;
      logic [12:0]        r_old;
      logic signed [17:0] x_old;
      u        = half_width(r - 15);
      r_old    = row_start_q ? 13'd0 : r_q[13*r +: 13];
      x_old    = row_start_q ? 18'sd0 : $signed(xm_q[18*r +: 18]);
      r_d[13*r +: 13]  = r_old + 13'(in_q[8*r +: 8]) - 13'(out_q[8*r +: 8]);
      xm_d[18*r +: 18] = x_old + 18'(u) * $signed({10'd0, in_q[8*r +: 8]})
                         + 18'(u + 1) * $signed({10'd0, out_q[8*r +: 8]})
                         - $signed({5'd0, r_old});
    end
  end

  always_comb begin
    m10_d = '0;
    m01_d = '0;
    for (int r = 0; r < Rows; r++) begin
      m10_d = m10_d + 22'($signed(xm_q[18*r +: 18]));
      m01_d = m01_d + 22'(r - 15) * $signed({9'd0, r_q[13*r +: 13]});
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else if (advance) begin
      valid_q <= {valid_q[1:0], in_valid_i};
    end
  end

  always_ff @(posedge clk_i) begin
    if (advance) begin
      if (in_valid_i) begin
        left_q <= win_i[8 * (15 * 31) +: 8];   // centre row, dx = -15
      end
      // Stage 1.
      in_q        <= in_d;
      out_q       <= out_d;
      row_start_q <= row_start_i;
      full1_q     <= full_i;
      x1_q        <= col_i - CoordW'(15);
      y1_q        <= y_i;
      // Stage 2: the row state moves on once per window.
      if (valid_q[0]) begin
        r_q  <= r_d;
        xm_q <= xm_d;
      end
      full2_q <= full1_q;
      x2c_q   <= x1_q;
      y2c_q   <= y1_q;
      // Stage 3.
      m10_q   <= m10_d;
      m01_q   <= m01_d;
      full3_q <= full2_q;
      x3_q    <= x2c_q;
      y3_q    <= y2c_q;
    end
  end

  assign out_valid_o = valid_q[2];
  assign m10_o       = m10_q;
  assign m01_o       = m01_q;
  assign full_o      = full3_q;
  assign x_o         = x3_q;
  assign y_o         = y3_q;

`ifndef SYNTHESIS
  a_out_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_valid_o && !out_ready_i |=> out_valid_o && $stable({m10_o, m01_o, x_o, y_o}));
`endif

endmodule
