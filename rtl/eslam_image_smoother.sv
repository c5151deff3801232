// eslam_image_smoother: the Image Smoother of the ORB Extractor (paper Fig. 4):
// 7x7 Gaussian (sigma 2) of one window, the separable integer kernel
// GAUSS_WEIGHTS (sums to 256) and one rounding (docs/spec.md, 5).
//
// Job:        S = (sum_{i,j} w[i] w[j] p(i, j) + 2^15) >> 16, 0..255. Window
//             pixel (dx, dy), dx, dy in -3..3, is at bits
//             [8 * ((dy + 3) * 7 + dx + 3) +: 8] of win_i (as eslam_fast_detector).
// Latency:    Latency cycles (>= 2: column sums registered, then row sum and
//             rounding and Latency - 2 delay stages in an eslam_pipe_delay).
// Throughput: one window per cycle.
// Stalls:     the pipeline holds while out_valid_o && !out_ready_i;
//             in_ready_o = !out_valid_o || out_ready_i.
module eslam_image_smoother #(
  parameter int Latency = 2   // >= 2: extra stages delay the result, e.g. to run beside the Harris score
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

  logic              advance;
  logic              col_valid_q;
  logic [111:0]      col_d, col_q;   // column c at [16*c +: 16]: vertical sums < 256 * 255
  logic [7:0]        pixel_d;
  logic              unused_low;     // the bits the rounding shift drops

  if (Latency < 2) begin : gen_latency_check
    $error("eslam_image_smoother: Latency must be at least 2");
  end

  // Stage 1: one vertical 7-tap sum per window column.
  always_comb begin
    col_d = '0;
    for (int c = 0; c < 7; c++) begin
      for (int r = 0; r < 7; r++) begin
        col_d[16*c +: 16] = col_d[16*c +: 16] +
                            16'(eslam_pkg::GAUSS_WEIGHTS[8*r +: 8]) * 16'(win_i[8*(7*r + c) +: 8]);
      end
    end
  end

  // Stage 2: the horizontal sum, then round half up and drop 16 bits.
  always_comb begin
    logic [23:0] sum;
    sum = 24'd32768;
    for (int c = 0; c < 7; c++) begin
      sum = sum + 24'(eslam_pkg::GAUSS_WEIGHTS[8*c +: 8]) * 24'(col_q[16*c +: 16]);
    end
    pixel_d    = sum[23:16];
    unused_low = ^sum[15:0];
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      col_valid_q <= 1'b0;
    end else if (advance) begin
      col_valid_q <= in_valid_i;
    end
  end

  always_ff @(posedge clk_i) begin
    if (advance) begin
      col_q <= col_d;
    end
  end

  // Stage 2 onwards: the delay line's advance is the whole pipeline's, so
  // stage 1 moves with it.
  eslam_pipe_delay #(.Width(8), .Stages(Latency - 1)) u_pixel (
    .clk_i, .rst_ni,
    .in_valid_i(col_valid_q), .in_ready_o(advance), .in_data_i(pixel_d),
    .out_valid_o, .out_ready_i, .out_data_o(pixel_o)
  );

  assign in_ready_o = advance;

`ifndef SYNTHESIS
  a_out_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_valid_o && !out_ready_i |=> out_valid_o && $stable(pixel_o));
`endif

endmodule
