// eslam_nms_lanes: the Score Cache and NMS of the ORB Extractor for Lanes
// keys a clock (issue 17, docs/rtl-architecture.md "Toward 200,000 cycles a
// frame", step 3): an eslam_wide_window_buffer of 3x3 keys and one eslam_nms
// per lane, in lockstep.
//
// Job:        the keys {candidate, strong, score[31:0]} of a width_i-wide
//             image (set before start_i) arrive as beats of Lanes keys in
//             raster order (lane k of beat b is column b * Lanes + k; lanes
//             past the row's end are padding). For every 3x3 window the
//             buffer completes, each lane whose window lies inside the image
//             (valid_o bit k) gives the NMS result of its centre (docs/spec.md
//             4: survive, and the centre's strong and score); lane k's centre
//             is (x_o + k, y_o). Beats whose lanes are all outside are not
//             shown (eslam_wide_window_buffer emits a beat when one of its
//             windows reaches no column left of 0; its full mask is valid_o).
// Latency:    3 cycles from a beat to the results of the windows it
//             completes (the buffer's 2, the NMS register).
// Throughput: one beat (Lanes keys) per cycle.
// Stalls:     the NMS registers hold while out_valid_o && !out_ready_i, and
//             the buffer then holds its beat; in_ready_o is the buffer's.
module eslam_nms_lanes #(
  parameter int Lanes    = 4,
  parameter int MaxWidth = 1280,
  parameter int CoordW   = 11
) (
  input  logic                     clk_i,
  input  logic                     rst_ni,

  input  logic                     start_i,
  input  logic [CoordW-1:0]        width_i,

  input  logic                     in_valid_i,
  output logic                     in_ready_o,
  input  logic [34*Lanes-1:0]      in_keys_i,    // lane k at [34k +: 34]

  output logic                     out_valid_o,
  input  logic                     out_ready_i,
  output logic [Lanes-1:0]         valid_o,      // lane k's window inside the image
  output logic [Lanes-1:0]         survive_o,
  output logic [Lanes-1:0]         strong_o,
  output logic [32*Lanes-1:0]      score_o,      // lane k at [32k +: 32]
  output logic [CoordW-1:0]        x_o,          // lane 0's centre (mod 2^CoordW)
  output logic [CoordW-1:0]        y_o
);

  localparam int Cols = 2 + Lanes;   // region columns

  logic                   w_valid, w_ready;
  logic [3*Cols*34-1:0]   region;
  logic [CoordW-1:0]      w_x, w_y;
  logic [Lanes-1:0]       w_full;
  logic                   unused_row_start;
  logic [CoordW-1:0]      unused_col;

  eslam_wide_window_buffer #(
    .Size(3), .DataW(34), .Lanes(Lanes), .MaxWidth(MaxWidth), .CoordW(CoordW)
  ) u_score_cache (
    .clk_i, .rst_ni, .start_i, .width_i,
    .in_valid_i, .in_ready_o, .in_data_i(in_keys_i),
    .out_valid_o(w_valid), .out_ready_i(w_ready), .win_o(region),
    .x_o(w_x), .y_o(w_y), .row_start_o(unused_row_start), .col_o(unused_col), .full_o(w_full)
  );

  logic [Lanes-1:0] nms_ready, nms_valid;
  logic             take;
  assign take    = out_valid_o && out_ready_i;
  assign w_ready = &nms_ready;

  for (genvar k = 0; k < Lanes; k++) begin : gen_lane
    // Lane k's 3x3 window: element (dx, dy) at [34 * ((dy + 1) * 3 + dx + 1) +: 34].
    logic [305:0]      win3;
    logic [CoordW-1:0] unused_x, unused_y;
    always_comb begin
      for (int dy = -1; dy <= 1; dy++) begin
        for (int dx = -1; dx <= 1; dx++) begin
          win3[34 * ((dy + 1) * 3 + dx + 1) +: 34] = region[34 * ((dy + 1) * Cols + k + dx + 1) +: 34];
        end
      end
    end

    eslam_nms #(.CoordW(CoordW)) u_nms (
      .clk_i, .rst_ni,
      .in_valid_i(w_valid && w_ready), .in_ready_o(nms_ready[k]), .win_i(win3),
      .x_i(w_x), .y_i(w_y),
      .out_valid_o(nms_valid[k]), .out_ready_i(take),
      .survive_o(survive_o[k]), .strong_o(strong_o[k]), .score_o(score_o[32*k +: 32]),
      .x_o(unused_x), .y_o(unused_y)
    );
  end

  // The beat's position and mask beside the lanes' results.
  always_ff @(posedge clk_i) begin
    if (w_valid && w_ready) begin
      x_o     <= w_x;
      y_o     <= w_y;
      valid_o <= w_full;
    end
  end

  assign out_valid_o = &nms_valid;

endmodule
