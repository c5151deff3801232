// eslam_moment_deltas: how the intensity-centroid moments of Orientation
// Computing (paper section 3.1, docs/spec.md 6) change when the circular
// patch dx^2 + dy^2 <= 15^2 slides one column to the right: the sums over
// the patch's 31 rows of what comes in and what goes out.
//
// Job:        row r (dy = r - 15, half-width u_r = ORIENT_HALF_WIDTH[|dy|])
//             gives in_r, the pixel entering at dx = u_r, and out_r, the one
//             leaving at dx = -u_r - 1 (0 when outside the image: the
//             caller's masking); at [8*r +: 8] of in_i / out_i. Then
//               dm00_o = sum_r (in_r - out_r)
//               dm10_o = sum_r (u_r in_r + (u_r + 1) out_r)
//               dm01_o = sum_r dy_r (in_r - out_r)
//             so that, with the moments m00, m10, m01 of the patch before the
//             slide, the moments after it are m00 + dm00, m10 + dm10 - m00
//             and m01 + dm01. No multiplier: rows 15 - k and 15 + k (same u)
//             are paired, the constant weights split into their bits, and
//             eslam_sum_tree adds the shifted terms, 4 a stage.
// Latency:    4 enabled cycles: the row pairs, three tree stages.
// Throughput: one slide per enabled cycle.
// Stalls:     every stage holds while en_i is low (the caller's pipeline
//             advance); no valid bits of its own.
module eslam_moment_deltas (
  input  logic               clk_i,
  input  logic               en_i,
  input  logic [247:0]       in_i,     // 31 rows x 8 bits
  input  logic [247:0]       out_i,
  output logic signed [21:0] dm00_o,
  output logic signed [21:0] dm10_o,
  output logic signed [21:0] dm01_o
);

  localparam int Pairs = 16;    // k = |dy| = 0..15: rows 15 - k and 15 + k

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

  // Per pair k: a = in - out, q = in + out, o = out over both rows,
  // e = (in - out) of row 15 + k minus that of row 15 - k.
  logic [AW*Pairs-1:0] a_d, a_q;
  logic [QW*Pairs-1:0] q_d, q_q, o_d, o_q;
  logic [EW*Pairs-1:0] e_d, e_q;                   // pair 0 unused (0)

  logic [M10W*M10Terms-1:0] m10_terms;
  logic [M01W*M01Terms-1:0] m01_terms;

  always_comb begin
    for (int p = 0; p < Pairs; p++) begin
      logic signed [AW-1:0] in_hi, in_lo, out_hi, out_lo;
      in_hi  = AW'(in_i[8*(15+p) +: 8]);
      out_hi = AW'(out_i[8*(15+p) +: 8]);
      in_lo  = (p == 0) ? '0 : AW'(in_i[8*(15-p) +: 8]);
      out_lo = (p == 0) ? '0 : AW'(out_i[8*(15-p) +: 8]);
      a_d[AW*p +: AW] = (in_hi + in_lo) - (out_hi + out_lo);
      q_d[QW*p +: QW] = QW'(in_hi + in_lo) + QW'(out_hi + out_lo);
      o_d[QW*p +: QW] = QW'(out_hi + out_lo);
      e_d[EW*p +: EW] = (p == 0) ? '0 : EW'((in_hi - out_hi) - (in_lo - out_lo));
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      a_q <= a_d;
      q_q <= q_d;
      o_q <= o_d;
      e_q <= e_d;
    end
  end

  // The terms: m00 = sum a_k; m10 = sum_k u_k q_k + sum_k o_k with u_k split
  // into its bits; m01 = sum_k k e_k with k split into its bits.
  always_comb begin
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
    .clk_i, .en_i, .terms_i(a_q), .sum_o(dm00_o)
  );
  eslam_sum_tree #(.N(M10Terms), .InW(M10W), .OutW(22), .MinStages(3)) u_m10 (
    .clk_i, .en_i, .terms_i(m10_terms), .sum_o(dm10_o)
  );
  eslam_sum_tree #(.N(M01Terms), .InW(M01W), .OutW(22), .MinStages(3)) u_m01 (
    .clk_i, .en_i, .terms_i(m01_terms), .sum_o(dm01_o)
  );

endmodule
