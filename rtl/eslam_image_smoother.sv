// eslam_image_smoother: the Image Smoother of the ORB Extractor (paper Fig. 4):
// 7x7 Gaussian (sigma 2) of one window, the separable integer kernel
// GAUSS_WEIGHTS (sums to 256) and one rounding (docs/spec.md, 5).
//
// Job:        S = (sum_{i,j} w[i] w[j] p(i, j) + 2^15) >> 16, 0..255. Window
//             pixel (dx, dy), dx, dy in -3..3, is at bits
//             [8 * ((dy + 3) * 7 + dx + 3) +: 8] of win_i (as eslam_fast_detector).
// Latency:    Latency cycles (>= 6): vertical pairs (rows 3 - k and 3 + k
//             share a weight), the column sums (an eslam_sum_tree, 2 stages),
//             horizontal pairs, the rounded sum (2 stages, and Latency - 6
//             more that only delay it). No multiplier: each weight is split into its bits
//             and the tree adds the shifted pair sums.
// Throughput: one window per cycle.
// Stalls:     the pipeline holds while out_valid_o && !out_ready_i;
//             in_ready_o = !out_valid_o || out_ready_i.
module eslam_image_smoother #(
  parameter int Latency = 6   // >= 6: extra stages delay the result, e.g. to run beside the Harris score
) (
  input  logic         clk_i,
  input  logic         rst_ni,

  input  logic         in_valid_i,
  output logic         in_ready_o,
  input  logic [391:0] win_i,

  output logic         out_valid_o,
  input  logic         out_ready_i,
  output logic [7:0]   pixel_o
);

  localparam int Taps = 4;                 // weight k = 0..3 of w[3 - k] = w[3 + k]

  function automatic int weight(input int k);   // w[3 - k]
    weight = 32'(eslam_pkg::GAUSS_WEIGHTS[8*(3-k) +: 8]);
  endfunction

  // Tree term of (tap k, weight bit b): the bits of the taps before k first.
  function automatic int term(input int k, input int b);
    int n;
    n = 0;
    for (int j = 0; j < Taps; j++) if (j < k) n = n + eslam_pkg::ones_below(weight(j), 8);
    term = n + eslam_pkg::ones_below(weight(k), b);
  endfunction

  localparam int Terms = term(Taps, 0);    // 11 for 18, 34, 49, 54
  localparam int VW    = 9;                // vertical pair sum
  localparam int CW    = 17;               // column sum < 256 * 255, signed
  localparam int HW    = CW + 1;           // horizontal pair sum
  localparam int ColTermW = VW + 7;        // v << b, b <= 6 (weights < 128), signed
  localparam int SumTermW = HW + 7;

  logic                  advance;
  logic [Latency-1:0]    valid_q;
  logic [VW*Taps*7-1:0]  v_d, v_q;         // column c, tap k at [VW*(Taps*c + k) +: VW]
  logic [ColTermW*Terms*7-1:0] col_terms;
  logic [CW*7-1:0]       cols;             // column c at [CW*c +: CW]
  logic [HW*Taps-1:0]    h_d, h_q;
  logic [SumTermW*(Terms+1)-1:0] sum_terms;
  logic signed [24:0]    sum;
  logic                  unused_bits;      // the bits the rounding shift drops

  if (eslam_pkg::SMOOTH_SHIFT != 16) begin : gen_shift_check
    $error("eslam_image_smoother: the pixel is bits 23:16 of the sum (SMOOTH_SHIFT 16)");
  end
  if (Latency < 6) begin : gen_latency_check
    $error("eslam_image_smoother: Latency must be at least 6");
  end
  for (genvar k = 1; k < Taps; k++) begin : gen_symmetry_check
    if (eslam_pkg::GAUSS_WEIGHTS[8*(3-k) +: 8] != eslam_pkg::GAUSS_WEIGHTS[8*(3+k) +: 8] ||
        eslam_pkg::GAUSS_WEIGHTS[8*(3-k) +: 8] >= 128) begin : gen_bad
      $error("eslam_image_smoother: GAUSS_WEIGHTS must be symmetric and below 128");
    end
  end

  assign advance    = !valid_q[Latency-1] || out_ready_i;
  assign in_ready_o = advance;

  // Stage 1: per column, the sums of the rows that share a weight.
  always_comb begin
    for (int c = 0; c < 7; c++) begin
      for (int k = 0; k < Taps; k++) begin
        v_d[VW*(Taps*c + k) +: VW] = (k == 0) ? VW'(win_i[8*(7*3 + c) +: 8])
            : VW'(win_i[8*(7*(3-k) + c) +: 8]) + VW'(win_i[8*(7*(3+k) + c) +: 8]);
      end
    end
  end

  // Stages 2-3: column c = sum_k w_k v_k, each weight bit a shifted term.
  always_comb begin
    col_terms = '0;
    for (int c = 0; c < 7; c++) begin
      for (int k = 0; k < Taps; k++) begin
        for (int b = 0; b < 8; b++) begin
          if (((weight(k) >> b) & 1) == 1) begin
            col_terms[ColTermW*(Terms*c + term(k, b)) +: ColTermW] =
                ColTermW'(v_q[VW*(Taps*c + k) +: VW]) << b;
          end
        end
      end
    end
  end

  for (genvar c = 0; c < 7; c++) begin : gen_col
    eslam_sum_tree #(.N(Terms), .InW(ColTermW), .OutW(CW), .MinStages(2)) u_col (
      .clk_i, .en_i(advance), .terms_i(col_terms[ColTermW*Terms*c +: ColTermW*Terms]),
      .sum_o(cols[CW*c +: CW])
    );
  end

  // Stage 4: the columns that share a weight.
  always_comb begin
    for (int k = 0; k < Taps; k++) begin
      h_d[HW*k +: HW] = (k == 0) ? HW'(cols[CW*3 +: CW])
                                 : HW'(cols[CW*(3-k) +: CW]) + HW'(cols[CW*(3+k) +: CW]);
    end
  end

  // Stages 5-6: sum_k w_k h_k + 2^15; the pixel is bits 23:16.
  always_comb begin
    sum_terms = '0;
    for (int k = 0; k < Taps; k++) begin
      for (int b = 0; b < 8; b++) begin
        if (((weight(k) >> b) & 1) == 1) begin
          sum_terms[SumTermW*term(k, b) +: SumTermW] = SumTermW'(h_q[HW*k +: HW]) << b;
        end
      end
    end
    sum_terms[SumTermW*Terms +: SumTermW] = SumTermW'(1 << (eslam_pkg::SMOOTH_SHIFT - 1));
  end

  // Its stages beyond the second are the delay to Latency.
  eslam_sum_tree #(.N(Terms + 1), .InW(SumTermW), .OutW(25), .MinStages(Latency - 4)) u_sum (
    .clk_i, .en_i(advance), .terms_i(sum_terms), .sum_o(sum)
  );

  assign unused_bits = ^{sum[24], sum[15:0]};

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else if (advance) begin
      valid_q <= {valid_q[Latency-2:0], in_valid_i};
    end
  end

  always_ff @(posedge clk_i) begin
    if (advance) begin
      v_q <= v_d;
      h_q <= h_d;
    end
  end

  assign pixel_o = sum[23:16];

  assign out_valid_o = valid_q[Latency-1];

`ifndef SYNTHESIS
  a_out_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_valid_o && !out_ready_i |=> out_valid_o && $stable(pixel_o));
`endif

endmodule
