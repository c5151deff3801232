// eslam_detect_lanes: the detect stage of the ORB Extractor for Lanes window
// centres a clock (issue 17, docs/rtl-architecture.md "Toward 200,000 cycles
// a frame", step 2): FAST (two thresholds) of each lane and the Image
// Smoother of all lanes (their column sums shared) in lockstep, on the window
// region of eslam_wide_window_buffer.
//
// Job:        region_i is Size 9 rows by 8 + Lanes columns (element (r, c) at
//             [8 * (r * (8 + Lanes) + c) +: 8], as eslam_wide_window_buffer
//             emits it); lane k's 7x7 window, centred on region element
//             (4, k + 4), goes to its own eslam_fast_detector, and rows
//             1..7, columns 1..Lanes+6 to one eslam_image_smoother #(Lanes)
//             (docs/spec.md 2 and 5). Per lane the
//             output is corner (at thresh_lo_i), strong (also at thresh_hi_i)
//             and the smoothed centre pixel, lane k at bit k / bits
//             [8k +: 8]; tag_i (the beat's position and full mask, say) comes
//             out beside them unchanged.
// Latency:    Latency cycles (>= 6, 14 beside the Harris score).
// Throughput: one beat (Lanes windows) per cycle.
// Stalls:     the pipeline holds while out_valid_o && !out_ready_i;
//             in_ready_o = !out_valid_o || out_ready_i (every lane and the
//             tag delay move together).
module eslam_detect_lanes #(
  parameter int Lanes   = 4,
  parameter int Latency = 14,
  parameter int TagW    = 26
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,

  input  logic [7:0]                thresh_hi_i,
  input  logic [7:0]                thresh_lo_i,

  input  logic                      in_valid_i,
  output logic                      in_ready_o,
  input  logic [9*(8+Lanes)*8-1:0]  region_i,
  input  logic [TagW-1:0]           tag_i,

  output logic                      out_valid_o,
  input  logic                      out_ready_i,
  output logic [Lanes-1:0]          corner_o,
  output logic [Lanes-1:0]          strong_o,
  output logic [8*Lanes-1:0]        smooth_o,
  output logic [TagW-1:0]           tag_o
);

  localparam int Cols = 8 + Lanes;

  if (Latency < 6) begin : gen_latency_check
    $error("eslam_detect_lanes: Latency must be at least 6 (the smoother's)");
  end

  // Every part takes and gives in the same cycles: one handshake for all.
  logic [Lanes-1:0] fast_ready, fast_valid;
  logic             tag_ready, tag_valid;

  for (genvar k = 0; k < Lanes; k++) begin : gen_lane
    // Lane k's 7x7 window: pixel (dx, dy) at [8 * ((dy + 3) * 7 + dx + 3) +: 8].
    logic [391:0] win7;
    always_comb begin
      for (int dy = -3; dy <= 3; dy++) begin
        for (int dx = -3; dx <= 3; dx++) begin
          win7[8 * ((dy + 3) * 7 + dx + 3) +: 8] = region_i[8 * ((dy + 4) * Cols + k + dx + 4) +: 8];
        end
      end
    end

    eslam_fast_detector #(.Latency(Latency)) u_fast (
      .clk_i, .rst_ni, .thresh_hi_i, .thresh_lo_i,
      .in_valid_i(in_valid_i && in_ready_o), .in_ready_o(fast_ready[k]), .win_i(win7),
      .out_valid_o(fast_valid[k]), .out_ready_i(out_valid_o && out_ready_i),
      .corner_o(corner_o[k]), .strong_o(strong_o[k])
    );
  end

  // The lanes' smoothed pixels from one smoother that shares their columns:
  // rows 1..7 and columns 1..Lanes+6 of the region (lane k's window is its
  // columns k + 1 .. k + 7).
  logic [7*(6+Lanes)*8-1:0] smooth_win;
  logic                     smooth_ready, smooth_valid;
  always_comb begin
    for (int r = 0; r < 7; r++) begin
      for (int c = 0; c < 6 + Lanes; c++) begin
        smooth_win[8 * (r * (6 + Lanes) + c) +: 8] = region_i[8 * ((r + 1) * Cols + c + 1) +: 8];
      end
    end
  end

  eslam_image_smoother #(.Lanes(Lanes), .Latency(Latency)) u_smoother (
    .clk_i, .rst_ni,
    .in_valid_i(in_valid_i && in_ready_o), .in_ready_o(smooth_ready), .win_i(smooth_win),
    .out_valid_o(smooth_valid), .out_ready_i(out_valid_o && out_ready_i),
    .pixel_o(smooth_o)
  );

  eslam_pipe_delay #(.Width(TagW), .Stages(Latency)) u_tag (
    .clk_i, .rst_ni,
    .in_valid_i(in_valid_i && in_ready_o), .in_ready_o(tag_ready), .in_data_i(tag_i),
    .out_valid_o(tag_valid), .out_ready_i(out_valid_o && out_ready_i), .out_data_o(tag_o)
  );

  assign in_ready_o  = (&fast_ready) && smooth_ready && tag_ready;
  assign out_valid_o = (&fast_valid) && smooth_valid && tag_valid;

endmodule
