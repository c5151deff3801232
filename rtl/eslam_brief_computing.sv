// eslam_brief_computing: BRIEF Computing of the ORB Extractor (paper Fig. 4):
// the raw RS-BRIEF descriptor (orientation 0) of the centre of a 31x31 window
// of the smoothed image (docs/spec.md, 7).
//
// Job:        raw bit i = S(p + s_i) > S(p + d_i) for the 256 tests of
//             eslam_pkg::RSBRIEF_TESTS (fixed taps: 512 window pixels wired
//             to 256 comparators; the rotation by the orientation bin is the
//             BRIEF Rotator's job). Window pixel (dx, dy) at
//             [8 * ((dy + 15) * 31 + dx + 15) +: 8], as eslam_wide_window_buffer
//             #(.Size(31)) delivers it.
// Latency:    Latency cycles (parameter, >= 2), so that it runs in lockstep
//             with eslam_moments_lanes (8): the comparisons go into an
//             eslam_pipe_delay of Latency stages.
// Throughput: one window per cycle.
// Stalls:     the pipeline holds while out_valid_o && !out_ready_i;
//             in_ready_o = !out_valid_o || out_ready_i.
module eslam_brief_computing #(
  parameter int Latency = 3
) (
  input  logic         clk_i,
  input  logic         rst_ni,

  input  logic         in_valid_i,
  output logic         in_ready_o,
  input  logic [7687:0] win_i,

  output logic         out_valid_o,
  input  logic         out_ready_i,
  output logic [255:0] raw_o
);

  if (Latency < 2) begin : gen_latency_check
    $error("eslam_brief_computing: Latency must be at least 2");
  end

  logic [255:0] raw_d;

  // Window index of offset (dx, dy).
  function automatic int tap(input logic [4:0] dx, input logic [4:0] dy);
    tap = 8 * ((32'($signed(dy)) + 15) * 31 + 32'($signed(dx)) + 15);
  endfunction

  for (genvar i = 0; i < 256; i++) begin : gen_test
    localparam logic [19:0] Test = eslam_pkg::RSBRIEF_TESTS[20*i +: 20];
    localparam int S = tap(Test[4:0], Test[9:5]);
    localparam int D = tap(Test[14:10], Test[19:15]);
    assign raw_d[i] = win_i[S +: 8] > win_i[D +: 8];
  end

  eslam_pipe_delay #(.Width(256), .Stages(Latency)) u_raw (
    .clk_i, .rst_ni,
    .in_valid_i, .in_ready_o, .in_data_i(raw_d),
    .out_valid_o, .out_ready_i, .out_data_o(raw_o)
  );

  // Most window pixels are no test's tap.
  logic unused_win;
  assign unused_win = ^win_i;

`ifndef SYNTHESIS
  a_out_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_valid_o && !out_ready_i |=> out_valid_o && $stable(raw_o));
`endif

endmodule
