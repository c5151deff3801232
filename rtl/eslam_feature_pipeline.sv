// eslam_feature_pipeline: the streaming core of the ORB Extractor (paper
// Fig. 4) for one pyramid level: pixels in, one feature record out for every
// NMS survivor, in raster order, with orientation and rotated RS-BRIEF
// descriptor (docs/spec.md 2-7; docs/rtl-architecture.md has the diagram).
//
// Job:        Image Cache (9x9 window) -> FAST (two thresholds), Harris score
//             and Image Smoother in lockstep -> key {candidate, strong, score}
//             and smoothed pixel per window centre. Keys -> Score Cache (3x3)
//             -> NMS -> survivor FIFO. Smoothed pixels -> Smoothened Image
//             Cache (31x31) -> orientation moments and BRIEF Computing in
//             lockstep -> merged with the survivor FIFO on (x, y) ->
//             orientation bin -> BRIEF Rotator -> eslam_pkg::feature_rec_t.
//             The descriptors are computed for every window; only survivors
//             are kept (the paper's rescheduling: compute, then filter).
//             The key and smoothed streams cover the centres 4..W-5 x 4..H-5
//             (a (W-8) x (H-8) image); a survivor is decided about 14 rows
//             before its 31x31 window arrives, and waits in the FIFO, which is
//             deep enough for the worst case (survivors have no survivor among
//             their 8 neighbours, so at most one in a 2x2 block: a quarter of
//             16 rows of MaxWidth, 5,120 at 1280), so the FIFO can never stall
//             the stream that empties it (a_survivors_fit).
//             frame_done_o rises when the frame has drained: every key has
//             left the NMS ((W-10) x (H-10) Score Cache windows), every
//             descriptor window has passed (W-8 per row of the rows 30 ..
//             H-9 of the sub-image, none for H <= 38) and the record
//             pipeline is empty. Nothing of the frame is left inside, so
//             start_i (one cycle, idle) may come in the same cycle; it
//             begins a frame with width_i x height_i (37..1280 x 37..1024),
//             both sampled at start_i.
// Latency:    about 19 rows of the level plus ~20 cycles, from a pixel to the
//             record of the feature 19 rows and columns above-left of it.
//             frame_done_o, with no stall: high 24 cycles after the cycle of
//             the last pixel's handshake for H >= 39 (the last descriptor
//             window; up to 33 while the last row's records leave), 19 for
//             H = 37, 38 (the last NMS result).
// Throughput: one pixel per cycle.
// Stalls:     out_ready_i low holds the record pipeline; the merge then holds
//             the descriptor windows, which hold the pixel stream (in_ready_o).
module eslam_feature_pipeline #(
  parameter int CoordW    = 11,
  parameter int MaxWidth  = 1280,
  parameter int FifoDepth = 4 * MaxWidth,  // survivors waiting for their window
  parameter int EmitDepth = 8              // records between the merge and the orientation bin
) (
  input  logic              clk_i,
  input  logic              rst_ni,

  input  logic              start_i,
  input  logic [CoordW-1:0] width_i,
  input  logic [CoordW-1:0] height_i,
  input  logic [1:0]        level_i,
  input  logic [7:0]        thresh_hi_i,
  input  logic [7:0]        thresh_lo_i,

  input  logic              in_valid_i,
  output logic              in_ready_o,
  input  logic [7:0]        in_data_i,

  output logic              out_valid_o,
  input  logic              out_ready_i,
  output logic [383:0]      out_rec_o,     // eslam_pkg::feature_rec_t
  output logic              frame_done_o
);

  localparam int Border = eslam_pkg::FEATURE_BORDER;   // 19

  // Sub-image of window centres (4 .. W-5): the key and smoothed streams
  // (its width goes to the window buffers, which sample it at start_i).
  logic [CoordW-1:0] sub_w, sub_h;
  assign sub_w = width_i - CoordW'(8);
  assign sub_h = height_i - CoordW'(8);

  // The frame's limits, registered at start_i, so that no subtraction of the
  // extent sits in a stream's path (issue 16).
  logic [CoordW-1:0] h_q;             // H
  logic [CoordW-1:0] x_hi_q, y_hi_q;  // W - Border, H - Border
  logic [CoordW-1:0] nms_h_q;         // Score Cache window rows, sub_h - 2
  logic [CoordW-1:0] win_rows_q;      // full rows of the smoothed window stream, sub_h - 30
  logic              no_windows_q;    // sub_h <= 30: no descriptor window
  always_ff @(posedge clk_i) begin
    if (start_i) begin
      h_q          <= height_i;
      x_hi_q       <= width_i - CoordW'(Border);
      y_hi_q       <= height_i - CoordW'(Border);
      nms_h_q      <= sub_h - CoordW'(2);
      win_rows_q   <= sub_h - CoordW'(30);
      no_windows_q <= sub_h <= CoordW'(30);
    end
  end

  // ---------------------------------------------------------------- Image Cache
  logic              w9_valid, w9_ready, w9_row_start, w9_full;
  logic [647:0]      w9_win;
  logic [CoordW-1:0] w9_x, w9_y, w9_col;

  eslam_wide_window_buffer #(
    .Size(9), .DataW(8), .Lanes(1), .MaxWidth(MaxWidth), .CoordW(CoordW)
  ) u_image_cache (
    .clk_i, .rst_ni, .start_i, .width_i,
    .in_valid_i, .in_ready_o, .in_data_i,
    .out_valid_o(w9_valid), .out_ready_i(w9_ready), .win_o(w9_win),
    .x_o(w9_x), .y_o(w9_y), .row_start_o(w9_row_start), .col_o(w9_col), .full_o(w9_full)
  );

  // The inner 7x7 window for FAST and the smoother.
  logic [391:0] w7_win;
  always_comb begin
    for (int dy = -3; dy <= 3; dy++) begin
      for (int dx = -3; dx <= 3; dx++) begin
        w7_win[8 * ((dy + 3) * 7 + dx + 3) +: 8] = w9_win[8 * ((dy + 4) * 9 + dx + 4) +: 8];
      end
    end
  end

  // ------------------------------------ FAST, Harris, smoother: 13-stage lockstep
  localparam int DetectLatency = 13;
  logic fast_in_ready, harris_in_ready, smooth_in_ready, pos_in_ready, detect_ready;
  logic fast_valid, harris_valid, smooth_valid, pos_valid, detect_valid, detect_take;
  logic fast_corner, fast_strong, harris_full;
  logic signed [31:0] harris_score;
  logic [7:0]         smooth_pixel;
  logic [2*CoordW-1:0] pos_data;

  assign detect_ready = fast_in_ready && harris_in_ready && smooth_in_ready && pos_in_ready;
  assign w9_ready     = detect_ready;

  eslam_fast_detector #(.Latency(DetectLatency)) u_fast (
    .clk_i, .rst_ni, .thresh_hi_i, .thresh_lo_i,
    .in_valid_i(w9_valid && detect_ready), .in_ready_o(fast_in_ready), .win_i(w7_win),
    .out_valid_o(fast_valid), .out_ready_i(detect_take),
    .corner_o(fast_corner), .strong_o(fast_strong)
  );

  eslam_harris_lanes #(.Lanes(1)) u_harris (
    .clk_i, .rst_ni,
    .in_valid_i(w9_valid && detect_ready), .in_ready_o(harris_in_ready),
    .region_i(w9_win), .in_row_start_i(w9_row_start),
    .out_valid_o(harris_valid), .out_ready_i(detect_take),
    .score_o(harris_score), .full_o(harris_full)
  );

  eslam_image_smoother #(.Latency(DetectLatency)) u_smoother (
    .clk_i, .rst_ni,
    .in_valid_i(w9_valid && detect_ready), .in_ready_o(smooth_in_ready), .win_i(w7_win),
    .out_valid_o(smooth_valid), .out_ready_i(detect_take), .pixel_o(smooth_pixel)
  );

  eslam_pipe_delay #(.Width(2 * CoordW), .Stages(DetectLatency)) u_detect_pos (
    .clk_i, .rst_ni,
    .in_valid_i(w9_valid && detect_ready), .in_ready_o(pos_in_ready),
    .in_data_i({w9_y, w9_x}),
    .out_valid_o(pos_valid), .out_ready_i(detect_take), .out_data_o(pos_data)
  );

  // Join: the four move in lockstep; take only when all are valid.
  logic [CoordW-1:0] det_x, det_y;
  logic              candidate;
  logic [33:0]       key;
  logic              key_ready, sm_ready, split_ready;

  assign detect_valid = fast_valid && harris_valid && smooth_valid && pos_valid;
  assign split_ready  = key_ready && sm_ready;
  assign detect_take  = detect_valid && split_ready;
  assign det_x        = pos_data[CoordW-1:0];
  assign det_y        = pos_data[2*CoordW-1:CoordW];
  // Candidates: FAST corners at Border - 1 .. W - Border (docs/spec.md, 2).
  assign candidate    = fast_corner && harris_full &&
                        (det_x >= CoordW'(Border - 1)) && (det_x <= x_hi_q) &&
                        (det_y >= CoordW'(Border - 1)) && (det_y <= y_hi_q);
  assign key          = {candidate, fast_strong, harris_score};

  // ----------------------------------------------------- Score Cache and NMS
  logic              w3_valid, w3_ready, w3_row_start, w3_full;
  logic [305:0]      w3_win;
  logic [CoordW-1:0] w3_x, w3_y, w3_col;

  eslam_wide_window_buffer #(
    .Size(3), .DataW(34), .Lanes(1), .MaxWidth(MaxWidth), .CoordW(CoordW)
  ) u_score_cache (
    .clk_i, .rst_ni, .start_i, .width_i(sub_w),
    .in_valid_i(detect_valid && sm_ready), .in_ready_o(key_ready), .in_data_i(key),
    .out_valid_o(w3_valid), .out_ready_i(w3_ready), .win_o(w3_win),
    .x_o(w3_x), .y_o(w3_y), .row_start_o(w3_row_start), .col_o(w3_col), .full_o(w3_full)
  );

  logic              nms_valid, nms_ready, nms_survive, nms_strong;
  logic signed [31:0] nms_score;
  logic [CoordW-1:0] nms_x, nms_y;

  eslam_nms #(.CoordW(CoordW)) u_nms (
    .clk_i, .rst_ni,
    .in_valid_i(w3_valid), .in_ready_o(w3_ready), .win_i(w3_win),
    .x_i(w3_x + CoordW'(4)), .y_i(w3_y + CoordW'(4)),
    .out_valid_o(nms_valid), .out_ready_i(nms_ready), .survive_o(nms_survive),
    .strong_o(nms_strong), .score_o(nms_score), .x_o(nms_x), .y_o(nms_y)
  );

  // Survivors in the feature area wait for their descriptor window.
  localparam int SurvW = 2 * CoordW + 33;
  logic             keep_survivor, fifo_push_ready, fifo_pop_valid, fifo_pop_ready;
  logic [SurvW-1:0] fifo_pop_data;
  logic [$clog2(FifoDepth+1):0] fifo_count;
  logic             fifo_behind;

  assign keep_survivor = nms_survive &&
                         (nms_x >= CoordW'(Border)) && (nms_x < x_hi_q) &&
                         (nms_y >= CoordW'(Border)) && (nms_y < y_hi_q);
  // The FIFO is never full (a_survivors_fit): its ready, a register, holds
  // the NMS without the keep test in the path of the key stream (issue 16).
  assign nms_ready     = fifo_push_ready;

  eslam_sync_fifo #(.Width(SurvW), .Depth(FifoDepth)) u_survivors (
    .clk_i, .rst_ni, .clear_i(start_i),
    .push_valid_i(nms_valid && keep_survivor), .push_ready_o(fifo_push_ready),
    .push_data_i({nms_strong, nms_score, nms_y - CoordW'(4), nms_x - CoordW'(4)}),
    .pop_valid_o(fifo_pop_valid), .pop_ready_i(fifo_pop_ready), .pop_data_o(fifo_pop_data),
    .count_o(fifo_count), .behind_o(fifo_behind)
  );

  // --------------------------------- Smoothened Image Cache, moments, BRIEF
  logic              w31_valid, w31_ready, w31_row_start, w31_full;
  logic [7687:0]     w31_win;
  logic [CoordW-1:0] w31_x, w31_y, w31_col;

  eslam_wide_window_buffer #(
    .Size(31), .DataW(8), .Lanes(1), .MaxWidth(MaxWidth), .CoordW(CoordW), .EmitPartial(1)
  ) u_smooth_cache (
    .clk_i, .rst_ni, .start_i, .width_i(sub_w),
    .in_valid_i(detect_valid && key_ready), .in_ready_o(sm_ready), .in_data_i(smooth_pixel),
    .out_valid_o(w31_valid), .out_ready_i(w31_ready), .win_o(w31_win),
    .x_o(w31_x), .y_o(w31_y), .row_start_o(w31_row_start), .col_o(w31_col), .full_o(w31_full)
  );

  logic mom_in_ready, brief_in_ready, desc_valid, desc_take, mom_valid, brief_valid;
  logic signed [21:0] m10, m01;
  logic               mom_full;
  logic [CoordW-1:0]  mom_x, mom_y;
  logic [255:0]       raw;

  assign w31_ready = mom_in_ready && brief_in_ready;

  localparam int MomentsLatency = 8;   // eslam_moments_lanes'

  eslam_moments_lanes #(.Lanes(1), .CoordW(CoordW)) u_moments (
    .clk_i, .rst_ni,
    .in_valid_i(w31_valid && w31_ready), .in_ready_o(mom_in_ready), .win_i(w31_win),
    .row_start_i(w31_row_start), .full_i(w31_full), .col_i(w31_col), .y_i(w31_y),
    .out_valid_o(mom_valid), .out_ready_i(desc_take),
    .m10_o(m10), .m01_o(m01), .full_o(mom_full), .x_o(mom_x), .y_o(mom_y)
  );

  eslam_brief_computing #(.Latency(MomentsLatency)) u_brief (
    .clk_i, .rst_ni,
    .in_valid_i(w31_valid && w31_ready), .in_ready_o(brief_in_ready), .win_i(w31_win),
    .out_valid_o(brief_valid), .out_ready_i(desc_take), .raw_o(raw)
  );

  assign desc_valid = mom_valid && brief_valid;

  // ------------------------------------------ merge windows with survivors
  // The window centre in level coordinates, and the FIFO head.
  logic [CoordW-1:0] wx, wy, hx, hy;   // window and head, in window-stream coordinates (level - 4)
  logic              head_strong;
  logic [31:0]       head_score;
  logic              match, head_after, emit, fetching, rec_fifo_ready;

  assign wx          = mom_x;
  assign wy          = mom_y;
  assign hx          = fifo_pop_data[CoordW-1:0];
  assign hy          = fifo_pop_data[2*CoordW-1:CoordW];
  assign head_score  = fifo_pop_data[2*CoordW +: 32];
  assign head_strong = fifo_pop_data[2*CoordW + 32];
  assign match       = fifo_pop_valid && (hx == wx) && (hy == wy);
  assign head_after  = fifo_pop_valid && ((hy > wy) || ((hy == wy) && (hx > wx)));

  // A window is dropped unless it is full and the survivor at its centre is
  // the FIFO head, which then goes with it into the record FIFO. Every
  // window waits while the survivor FIFO fetches its next word or the record
  // FIFO is full: registers only, so that neither the head comparison nor
  // the record path's ready reaches the window stream (issue 16). No two
  // survivors are neighbours, so the next head is in place before the
  // window that could match it.
  assign fetching  = !fifo_pop_valid && fifo_behind;
  assign desc_take = desc_valid && rec_fifo_ready && !fetching;
  // A head behind the windows cannot happen (a_head_not_behind); if it did,
  // popping it with the window keeps the stream going instead of hanging.
  assign emit           = desc_take && mom_full && match;
  assign fifo_pop_ready = desc_take && mom_full && fifo_pop_valid && !head_after;

  // ----------------------------- orientation bin and BRIEF Rotator, records
  // The record FIFO decouples the merge from the record path (and the heap
  // behind it): its ready is a register.
  localparam int SideW = 256 + 2 * CoordW + 33;
  localparam int EmitW = 44 + SideW;
  logic bin_in_ready, side_in_ready, bin_valid, side_valid, bin_take;
  logic em_valid, em_ready;
  logic [EmitW-1:0] em_data;
  logic [4:0]       bin;
  logic [SideW-1:0] side;
  logic [$clog2(EmitDepth+1):0] em_count;
  logic             unused_em_count, em_behind;

  eslam_sync_fifo #(.Width(EmitW), .Depth(EmitDepth)) u_emitted (
    .clk_i, .rst_ni, .clear_i(1'b0),
    .push_valid_i(emit), .push_ready_o(rec_fifo_ready),
    .push_data_i({m10, m01, raw, head_strong, head_score, hy + CoordW'(4), hx + CoordW'(4)}),
    .pop_valid_o(em_valid), .pop_ready_i(em_ready), .pop_data_o(em_data),
    .count_o(em_count), .behind_o(em_behind)
  );

  assign unused_em_count = ^{em_count, em_behind};
  assign em_ready        = em_valid && bin_in_ready && side_in_ready;

  eslam_orientation_bin u_bin (
    .clk_i, .rst_ni,
    .in_valid_i(em_ready), .in_ready_o(bin_in_ready),
    .m10_i(em_data[EmitW-1 -: 22]), .m01_i(em_data[EmitW-23 -: 22]),
    .out_valid_o(bin_valid), .out_ready_i(bin_take), .bin_o(bin)
  );

  eslam_pipe_delay #(.Width(SideW), .Stages(5)) u_bin_side (
    .clk_i, .rst_ni,
    .in_valid_i(em_ready), .in_ready_o(side_in_ready),
    .in_data_i(em_data[SideW-1:0]),
    .out_valid_o(side_valid), .out_ready_i(bin_take), .out_data_o(side)
  );

  logic rot_in_ready, rot_side_ready, rot_valid, rot_side_valid, rec_ready;
  logic [255:0] desc;
  logic [2*CoordW+37:0] rot_side;   // {bin, strong, score, y, x}

  assign bin_take  = bin_valid && side_valid && rot_in_ready && rot_side_ready;

  eslam_brief_rotator u_rotator (
    .clk_i, .rst_ni,
    .in_valid_i(bin_take), .in_ready_o(rot_in_ready),
    .in_desc_i(side[SideW-1 -: 256]), .in_bin_i(bin),
    .out_valid_o(rot_valid), .out_ready_i(rec_ready), .out_desc_o(desc)
  );

  eslam_pipe_delay #(.Width(2 * CoordW + 38), .Stages(1)) u_rot_side (
    .clk_i, .rst_ni,
    .in_valid_i(bin_take), .in_ready_o(rot_side_ready),
    .in_data_i({bin, side[2*CoordW +: 33], side[2*CoordW-1:0]}),
    .out_valid_o(rot_side_valid), .out_ready_i(rec_ready), .out_data_o(rot_side)
  );

  eslam_pkg::feature_rec_t rec;
  always_comb begin
    rec             = '0;
    rec.x           = 16'(rot_side[CoordW-1:0]);
    rec.y           = 16'(rot_side[2*CoordW-1:CoordW]);
    rec.level       = {6'd0, level_i};
    rec.orientation = {3'd0, rot_side[2*CoordW+33 +: 5]};
    rec.flags       = {7'd0, rot_side[2*CoordW+32]};
    rec.score       = rot_side[2*CoordW +: 32];
    rec.descriptor  = desc;
  end

  assign out_valid_o = rot_valid && rot_side_valid;
  assign rec_ready   = out_valid_o && out_ready_i;
  assign out_rec_o   = rec;

  // ------------------------------------------------------------ frame end
  // Descriptor windows in a frame: every column of the rows 30 .. sub_h - 1.
  // NMS results in a frame: one per Score Cache window, centres 1 .. sub_w - 2
  // x 1 .. sub_h - 2; the last one leaves with the last key, so the Image
  // Cache, the detect pipeline, the Score Cache and the NMS are then empty.
  // For sub_h > 30 the last descriptor window comes later still (its path is
  // longer, and it is never ahead of the keys); for sub_h <= 30 there is none,
  // and only this count keeps frame_done_o low while keys are in flight.
  // Each count is a raster position (eslam_raster_counter: no multiplier
  // for W x H, issue 16): a stream is done when its row reaches its height.
  logic [7:0]          in_flight_q;   // records between the merge and the output
  logic                started_q;
  logic [CoordW-1:0]   nms_w;         // Score Cache windows per row
  logic [CoordW-1:0]   pix_row, score_row, win_row;
  logic                pixels_done, scores_done, windows_done, score_step;
  logic [3*CoordW-1:0] unused_cols;
  logic [2:0]          unused_ends;
  assign nms_w       = sub_w - CoordW'(2);

  eslam_raster_counter #(.CoordW(CoordW)) u_pixels_in (
    .clk_i, .rst_ni, .start_i, .step_i(in_valid_i && in_ready_o), .width_i,
    .x_o(unused_cols[0 +: CoordW]), .y_o(pix_row), .row_end_o(unused_ends[0])
  );
  eslam_raster_counter #(.CoordW(CoordW)) u_scores_out (
    .clk_i, .rst_ni, .start_i, .step_i(score_step), .width_i(nms_w),
    .x_o(unused_cols[CoordW +: CoordW]), .y_o(score_row), .row_end_o(unused_ends[1])
  );
  eslam_raster_counter #(.CoordW(CoordW)) u_windows_out (
    .clk_i, .rst_ni, .start_i, .step_i(desc_valid && desc_take), .width_i(sub_w),
    .x_o(unused_cols[2*CoordW +: CoordW]), .y_o(win_row), .row_end_o(unused_ends[2])
  );

  assign score_step   = nms_valid && nms_ready && !scores_done;
  assign pixels_done  = pix_row == h_q;
  assign scores_done  = score_row == nms_h_q;
  assign windows_done = no_windows_q || (win_row == win_rows_q);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      in_flight_q    <= '0;
      started_q      <= 1'b0;
    end else if (start_i) begin
      in_flight_q    <= '0;
      started_q      <= 1'b1;
    end else begin
      in_flight_q <= in_flight_q + 8'(emit) - 8'(out_valid_o && out_ready_i);
    end
  end

  assign frame_done_o = started_q && pixels_done && scores_done && windows_done &&
                        (in_flight_q == '0);

  // Unused window-buffer outputs.
  logic unused_outputs;
  assign unused_outputs = ^{w9_col, w9_full, w3_row_start, w3_col, w3_full, w31_x, unused_cols,
                            fifo_count,
                            unused_ends};

`ifndef SYNTHESIS
  // A survivor always finds its window: the head never falls behind the windows.
  a_head_not_behind: assert property (@(posedge clk_i) disable iff (!rst_ni)
      desc_valid && mom_full && fifo_pop_valid |-> match || head_after);
  // The survivor FIFO is never full when a survivor comes (the bound above).
  a_survivors_fit: assert property (@(posedge clk_i) disable iff (!rst_ni)
      nms_valid && keep_survivor |-> fifo_push_ready);
  // No NMS result beyond the frame's count (frame_done_o would be early).
  a_scores_counted: assert property (@(posedge clk_i) disable iff (!rst_ni)
      nms_valid && nms_ready && !start_i |-> !scores_done);
`endif

endmodule
