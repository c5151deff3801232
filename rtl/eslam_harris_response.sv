// eslam_harris_response: the Harris corner response of the FAST Detection
// block (paper Fig. 4, docs/spec.md 3) from the 7x7 window sums of the
// gradient products, the last stages of each lane of eslam_harris_lanes.
//
// Job:        with sxx_i, syy_i, sxy_i the window sums of Ix^2, Iy^2, Ix Iy:
//               a = sxx >> 11, b = syy >> 11, c = sxy >>> 11
//               score_o = a b - c^2 - ((41 (a + b)^2) >> 10)
//             (HARRIS_SHIFT, HARRIS_K_Q10; fits 32 bits: docs/spec.md, 3).
// Latency:    5 enabled cycles, each registered: a, b, c and a + b; their
//             products (the DSP48E1's M register) and again (its P register,
//             so that no add is packed behind a product in the same cycle);
//             41 (a + b)^2 by shift-add and ab - c^2; the score.
// Throughput: one response per enabled cycle; 3 multipliers (a b, c^2,
//             (a + b)^2), inputs and outputs registered.
// Stalls:     every stage holds while en_i is low (the caller's pipeline
//             advance); no valid bits of its own.
module eslam_harris_response (
  input  logic               clk_i,
  input  logic               en_i,
  input  logic signed [27:0] sxx_i,
  input  logic signed [27:0] syy_i,
  input  logic signed [27:0] sxy_i,
  output logic signed [31:0] score_o
);

  localparam int SumW = 28 - eslam_pkg::HARRIS_SHIFT;

  if (eslam_pkg::HARRIS_K_Q10 != 41) begin : gen_k_check
    $error("eslam_harris_response: stage 4 multiplies by 41 = 32 + 8 + 1 (HARRIS_K_Q10)");
  end

  // Stage 1: a, b, c = the window sums >>> HARRIS_SHIFT, and a + b.
  logic signed [SumW-1:0] a_q, b_q, c_q;
  logic signed [SumW:0]   tr_q;
  // Stages 2-3: products, twice registered.
  logic signed [33:0]     ab_q, ab2_q, cc_q, cc2_q;
  logic [37:0]            tr2_q, tr22_q;
  // Stage 4: 41 (a + b)^2 (38 bits) and ab - c^2.
  logic [37:0]            ktr2_q;
  logic signed [38:0]     det_q, s;
  // Stage 5: the score.
  logic signed [31:0]     score_q;
  logic                   unused_bits;

  assign s           = det_q - 39'({1'b0, ktr2_q} >> 10);
  assign unused_bits = ^{s[38:32], sxx_i[eslam_pkg::HARRIS_SHIFT-1:0],
                         syy_i[eslam_pkg::HARRIS_SHIFT-1:0], sxy_i[eslam_pkg::HARRIS_SHIFT-1:0]};

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      a_q     <= sxx_i[27 -: SumW];
      b_q     <= syy_i[27 -: SumW];
      c_q     <= sxy_i[27 -: SumW];
      tr_q    <= (SumW+1)'(sxx_i[27 -: SumW]) + (SumW+1)'(syy_i[27 -: SumW]);
      ab_q    <= 34'(a_q) * 34'(b_q);
      cc_q    <= 34'(c_q) * 34'(c_q);
      tr2_q   <= 38'(38'(tr_q) * 38'(tr_q));
      ab2_q   <= ab_q;
      cc2_q   <= cc_q;
      tr22_q  <= tr2_q;
      ktr2_q  <= (tr22_q << 5) + (tr22_q << 3) + tr22_q;
      det_q   <= 39'(ab2_q) - 39'(cc2_q);
      score_q <= s[31:0];
    end
  end

  assign score_o = score_q;

endmodule
