// eslam_orientation_moments: the moments of Orientation Computing (paper
// section 3.1): m10 = sum dx S(p + d), m01 = sum dy S(p + d) over the circular
// patch dx^2 + dy^2 <= 15^2 of the smoothed image (docs/spec.md, 6), for every
// pixel, at one window per clock.
//
// Job:        takes the 31x31 windows of eslam_wide_window_buffer #(.Size(31),
//             .EmitPartial(1)): every column of every full row, in order, with
//             row_start_i on column 0 and full_i when the window is inside.
//             The patch slides one column a window: in row r (dy = r - 15,
//             half-width u_r = ORIENT_HALF_WIDTH) the pixel at dx = u_r comes
//             in (in_r) and the one at dx = -u_r - 1 leaves (out_r), with
//             pixels left of the row start counted as 0 (the older window
//             columns still hold the previous row). The leaving pixel of the
//             centre row (u = 15) has left the window: it is kept from the
//             previous window. With m00 = sum S(p + d), every moment moves by
//             what comes in and goes out:
//               m00 += sum_r (in_r - out_r)
//               m10 += sum_r (u_r in_r + (u_r + 1) out_r) - m00(old)
//               m01 += sum_r dy_r (in_r - out_r)
//             (all three 0 before column 0 of a row). The three window sums
//             need no multiplier: rows 15 - k and 15 + k (same u) are paired,
//             the constant weights split into their bits, and eslam_sum_tree
//             adds the shifted terms, 4 a stage. Window pixel (dx, dy) at
//             [8 * ((dy + 15) * 31 + dx + 15) +: 8].
// Latency:    6 cycles (pixels gathered, row pairs, three tree stages, the
//             moments).
// Throughput: one window per cycle.
// Stalls:     the pipeline holds while out_valid_o && !out_ready_i;
//             in_ready_o = !out_valid_o || out_ready_i. The moments advance
//             only with an accepted window.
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

  localparam int Rows   = 31;
  localparam int Pairs  = 16;    // k = |dy| = 0..15: rows 15 - k and 15 + k
  localparam int Stages = 6;

  function automatic int half_width(input int k);
    half_width = 32'(eslam_pkg::ORIENT_HALF_WIDTH[4*k +: 4]);
  endfunction

  // The m10 tree's terms: the bits of u_0, u_1, ... (pair k's bit b at
  // m10_term(k, b)), then the Pairs out-terms.
  function automatic int m10_ones(input int k);   // bits of u_j over the pairs j < k
    int n;
    n = 0;
    for (int j = 0; j < Pairs; j++) if (j < k) n = n + eslam_pkg::ones_below(half_width(j), 4);
    m10_ones = n;
  endfunction

  function automatic int m10_term(input int k, input int b);
    m10_term = m10_ones(k) + eslam_pkg::ones_below(half_width(k), b);
  endfunction

  // The m01 tree's terms: the bits of k for k = 1, 2, ... (pair k's bit b at
  // m01_term(k, b)).
  function automatic int m01_term(input int k, input int b);
    int n;
    n = 0;
    for (int j = 1; j < Pairs; j++) if (j < k) n = n + eslam_pkg::ones_below(j, 4);
    m01_term = n + eslam_pkg::ones_below(k, b);
  endfunction

  localparam int M10Terms = m10_ones(Pairs) + Pairs;
  localparam int M01Terms = m01_term(Pairs, 0);
  localparam int AW = 10, QW = 11, EW = 10;   // pair sums: a, e signed; q, o unsigned
  localparam int M10W = QW + 4;                // q << 3, signed
  localparam int M01W = EW + 3;                // e << 3

  logic              advance;
  logic [Stages-1:0] valid_q;

  // Stage 1: the entering and leaving pixel of every row (0 left of the row).
  logic [8*Rows-1:0] in_d, in_q, out_d, out_q;     // row r at [8*r +: 8]
  logic [7:0]        left_q;                       // centre row, dx = -15, previous window

  // Stage 2: per pair k, a = in - out, q = in + out, o = out over both rows,
  // e = (in - out) of row 15 + k minus that of row 15 - k.
  logic [AW*Pairs-1:0] a_d, a_q;
  logic [QW*Pairs-1:0] q_d, q_q, o_d, o_q;
  logic [EW*Pairs-1:0] e_d, e_q;                   // pair 0 unused (0)

  // Stages 3-5: the window sums.
  logic [AW*Pairs-1:0]      m00_terms;
  logic [M10W*M10Terms-1:0] m10_terms;
  logic [M01W*M01Terms-1:0] m01_terms;
  logic signed [21:0]       dm00, dm10, dm01;

  // Stage 6: the moments after the window (and m00).
  logic signed [21:0] m00_q, m10_q, m01_q, m00_old, m10_old, m01_old;

  // Side data beside the stages: {full, row start, y, x}.
  localparam int SideW = 2 * CoordW + 2;
  // Stages 0 .. Stages-2 shift (a shift-register LUT in the FPGA); the last
  // one is a flip-flop with reset, which a shift-register LUT cannot hold, so
  // that x_o / y_o leave from a fast clock-to-out (issue 16: the merge
  // compares them with the survivor FIFO's head).
  logic [SideW*(Stages-1)-1:0] side_q;             // stage i at [SideW*i +: SideW]
  logic [SideW-1:0]        side_out_q;             // stage Stages-1
  logic [SideW-1:0]        side_in, side_acc;
  logic                    row_start_acc;

  assign advance    = !valid_q[Stages-1] || out_ready_i;
  assign in_ready_o = advance;
  assign side_in    = {full_i, row_start_i, y_i, col_i - CoordW'(15)};

  always_comb begin
    logic signed [CoordW+1:0] centre;
    centre = $signed({2'b00, col_i}) - (CoordW+2)'(15);
    for (int r = 0; r < Rows; r++) begin
      int u;
      u = half_width((r < 15) ? 15 - r : r - 15);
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
    for (int k = 0; k < Pairs; k++) begin
      logic signed [AW-1:0] in_hi, in_lo, out_hi, out_lo;
      in_hi  = AW'(in_q[8*(15+k) +: 8]);
      out_hi = AW'(out_q[8*(15+k) +: 8]);
      in_lo  = (k == 0) ? '0 : AW'(in_q[8*(15-k) +: 8]);
      out_lo = (k == 0) ? '0 : AW'(out_q[8*(15-k) +: 8]);
      a_d[AW*k +: AW] = (in_hi + in_lo) - (out_hi + out_lo);
      q_d[QW*k +: QW] = QW'(in_hi + in_lo) + QW'(out_hi + out_lo);
      o_d[QW*k +: QW] = QW'(out_hi + out_lo);
      e_d[EW*k +: EW] = (k == 0) ? '0 : EW'((in_hi - out_hi) - (in_lo - out_lo));
    end
  end

  // The terms: m00 = sum a_k; m10 = sum_k u_k q_k + sum_k o_k with u_k split
  // into its bits; m01 = sum_k k e_k with k split into its bits.
  always_comb begin
    m00_terms = a_q;
    m10_terms = '0;
    m01_terms = '0;
    for (int k = 0; k < Pairs; k++) begin
      for (int b = 0; b < 4; b++) begin
        if (half_width(k) % (2 << b) >= (1 << b)) begin
          m10_terms[M10W * m10_term(k, b) +: M10W] = M10W'(q_q[QW*k +: QW]) << b;
        end
        if (k > 0 && k % (2 << b) >= (1 << b)) begin
          m01_terms[M01W * m01_term(k, b) +: M01W] = M01W'($signed(e_q[EW*k +: EW])) <<< b;
        end
      end
      m10_terms[M10W * (M10Terms - Pairs + k) +: M10W] = M10W'(o_q[QW*k +: QW]);
    end
  end

  eslam_sum_tree #(.N(Pairs), .InW(AW), .OutW(22), .MinStages(3)) u_m00 (
    .clk_i, .en_i(advance), .terms_i(m00_terms), .sum_o(dm00)
  );
  eslam_sum_tree #(.N(M10Terms), .InW(M10W), .OutW(22), .MinStages(3)) u_m10 (
    .clk_i, .en_i(advance), .terms_i(m10_terms), .sum_o(dm10)
  );
  eslam_sum_tree #(.N(M01Terms), .InW(M01W), .OutW(22), .MinStages(3)) u_m01 (
    .clk_i, .en_i(advance), .terms_i(m01_terms), .sum_o(dm01)
  );

  // Stage 6: the moments move on once per window (from 0 at a row start).
  assign side_acc      = side_q[SideW*(Stages-2) +: SideW];
  assign row_start_acc = side_acc[2*CoordW];
  assign m00_old       = row_start_acc ? 22'sd0 : m00_q;
  assign m10_old       = row_start_acc ? 22'sd0 : m10_q;
  assign m01_old       = row_start_acc ? 22'sd0 : m01_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q    <= '0;
      side_out_q <= '0;
    end else if (advance) begin
      valid_q    <= {valid_q[Stages-2:0], in_valid_i};
      side_out_q <= side_acc;
    end
  end

  always_ff @(posedge clk_i) begin
    if (advance) begin
      if (in_valid_i) begin
        left_q <= win_i[8 * (15 * 31) +: 8];   // centre row, dx = -15
      end
      in_q   <= in_d;
      out_q  <= out_d;
      a_q    <= a_d;
      q_q    <= q_d;
      o_q    <= o_d;
      e_q    <= e_d;
      side_q <= {side_q[SideW*(Stages-2)-1:0], side_in};
      if (valid_q[Stages-2]) begin
        m00_q <= m00_old + dm00;
        m10_q <= m10_old + dm10 - m00_old;
        m01_q <= m01_old + dm01;
      end
    end
  end

  assign out_valid_o = valid_q[Stages-1];
  assign m10_o       = m10_q;
  assign m01_o       = m01_q;
  assign full_o      = side_out_q[2*CoordW + 1];
  assign x_o         = side_out_q[0 +: CoordW];
  assign y_o         = side_out_q[CoordW +: CoordW];

`ifndef SYNTHESIS
  a_out_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_valid_o && !out_ready_i |=> out_valid_o && $stable({m10_o, m01_o, x_o, y_o}));
`endif

endmodule
