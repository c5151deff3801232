// eslam_feature_pipeline: the streaming core of the ORB Extractor (paper
// Fig. 4) for one pyramid level: pixels in, one feature record out for every
// NMS survivor, in raster order, with orientation and rotated RS-BRIEF
// descriptor (docs/spec.md 2-7; docs/rtl-architecture.md has the diagram).
//
// Job:        Image Cache (9x9 windows) -> FAST (two thresholds), Harris
//             score and Image Smoother in lockstep -> key {candidate, strong,
//             score} and smoothed pixel per window centre. Keys -> Score Cache
//             (3x3) -> NMS -> survivor FIFO. Smoothed pixels -> Smoothened
//             Image Cache (31x31) -> orientation moments and BRIEF Computing
//             in lockstep -> merged with the survivor FIFO on (x, y) ->
//             orientation bin -> BRIEF Rotator -> eslam_pkg::feature_rec_t.
//             Lanes (1 or 2) pixels a beat (issue 17): a row of W pixels is
//             ceil(W / Lanes) beats, lane k of beat b column b * Lanes + k
//             (lanes past the row's end are padding, never shown in a full
//             window); every stage to the merge works on Lanes centres a beat
//             (eslam_wide_window_buffer, eslam_detect_lanes,
//             eslam_harris_lanes, eslam_nms_lanes, eslam_moments_lanes, one
//             BRIEF Computing a lane). No two survivors are neighbours, so a
//             beat of at most 2 adjacent centres holds at most one: one
//             survivor a beat into the FIFO, one record a beat out of the
//             merge, and the record path behind it (orientation bin, rotator)
//             stays one record a clock. Records come out in raster order.
//             The descriptors are computed for every window; only survivors
//             are kept (the paper's rescheduling: compute, then filter).
//             The key and smoothed streams cover the centres 4..W-5 x 4..H-5
//             (a (W-8) x (H-8) image); a survivor is decided about 14 rows
//             before its 31x31 window arrives, and waits in the FIFO, which is
//             deep enough for the worst case (survivors have no survivor among
//             their 8 neighbours, so at most one in a 2x2 block: a quarter of
//             16 rows of MaxWidth, 5,120 at 1280), so the FIFO can never stall
//             the stream that empties it (a_survivors_fit).
//             frame_done_o rises when the frame has drained: every key beat
//             has left the NMS (the Score Cache's beats of rows 1 .. H-10 of
//             the sub-image), every descriptor beat has passed (every beat of
//             the rows 30 .. H-9 of the sub-image, none for H <= 38) and the
//             record pipeline is empty. Nothing of the frame is left inside,
//             so start_i (one cycle, idle) may come in the same cycle; it
//             begins a frame with width_i x height_i (37..1280 x 37..1024),
//             both sampled at start_i.
// Latency:    about 19 rows of the level plus ~20 cycles, from a pixel to the
//             record of the feature 19 rows and columns above-left of it.
//             frame_done_o, with no stall: high 26 cycles after the cycle of
//             the last pixel's handshake for H >= 39 (the last descriptor
//             window; up to 35 while the last row's records leave), 19 for
//             H = 37, 38 (the last NMS result).
// Throughput: one beat (Lanes pixels) per cycle: ceil(W / Lanes) x H cycles a
//             level plus the drain.
// Stalls:     out_ready_i low holds the record pipeline; the merge then holds
//             the descriptor windows, which hold the pixel stream (in_ready_o).
module eslam_feature_pipeline #(
  parameter int CoordW    = 11,
  parameter int MaxWidth  = 1280,
  parameter int Lanes     = 1,                // pixels a beat: 1 or 2
  parameter int FifoDepth = 4 * MaxWidth,     // survivors waiting for their window
  parameter int EmitDepth = 8                 // records between the merge and the orientation bin
) (
  input  logic                  clk_i,
  input  logic                  rst_ni,

  input  logic                  start_i,
  input  logic [CoordW-1:0]     width_i,
  input  logic [CoordW-1:0]     height_i,
  input  logic [1:0]            level_i,
  input  logic [7:0]            thresh_hi_i,
  input  logic [7:0]            thresh_lo_i,

  input  logic                  in_valid_i,
  output logic                  in_ready_o,
  input  logic [8*Lanes-1:0]    in_data_i,     // lane k at [8k +: 8]: column b * Lanes + k

  output logic                  out_valid_o,
  input  logic                  out_ready_i,
  output logic [383:0]          out_rec_o,     // eslam_pkg::feature_rec_t
  output logic                  frame_done_o
);

  localparam int Border = eslam_pkg::FEATURE_BORDER;   // 19
  localparam int LaneW  = (Lanes > 1) ? $clog2(Lanes) : 1;

  // Two survivors are never neighbours, so a beat of 1 or 2 adjacent centres
  // holds at most one: the survivor FIFO takes one a beat and the merge
  // matches one a beat. 4 lanes need a merge that takes two heads a beat.
  if (Lanes != 1 && Lanes != 2) begin : gen_lanes_check
    $error("eslam_feature_pipeline: Lanes must be 1 or 2");
  end

  // Sub-image of window centres (4 .. W-5): the key and smoothed streams
  // (its width goes to the window buffers, which sample it at start_i).
  logic [CoordW-1:0] sub_w, sub_h;
  assign sub_w = width_i - CoordW'(8);
  assign sub_h = height_i - CoordW'(8);

  // Beats in a row of n columns: ceil(n / Lanes).
  function automatic logic [CoordW-1:0] beats_of(logic [CoordW-1:0] n);
    beats_of = (n + CoordW'(Lanes - 1)) >> (Lanes > 1 ? LaneW : 0);
  endfunction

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
  localparam int Cols9 = 8 + Lanes;   // region columns
  logic                  w9_valid, w9_ready, w9_row_start;
  logic [9*Cols9*8-1:0]  w9_win;
  logic [Lanes-1:0]      w9_full;
  logic [CoordW-1:0]     w9_x, w9_y, w9_col;

  eslam_wide_window_buffer #(
    .Size(9), .DataW(8), .Lanes(Lanes), .MaxWidth(MaxWidth), .CoordW(CoordW)
  ) u_image_cache (
    .clk_i, .rst_ni, .start_i, .width_i,
    .in_valid_i, .in_ready_o, .in_data_i,
    .out_valid_o(w9_valid), .out_ready_i(w9_ready), .win_o(w9_win),
    .x_o(w9_x), .y_o(w9_y), .row_start_o(w9_row_start), .col_o(w9_col), .full_o(w9_full)
  );

  // ------------------------------ FAST, smoother, Harris: 13-stage lockstep
  localparam int DetectLatency = 13;
  logic detect_in_ready, harris_in_ready, detect_ready;
  logic det_valid, harris_valid, detect_valid, detect_take;
  logic [Lanes-1:0]       fast_corner, fast_strong, harris_full;
  logic [32*Lanes-1:0]    harris_score;
  logic [8*Lanes-1:0]     smooth_pixels;
  logic [2*CoordW-1:0]    pos_data;

  assign detect_ready = detect_in_ready && harris_in_ready;
  assign w9_ready     = detect_ready;

  eslam_detect_lanes #(.Lanes(Lanes), .Latency(DetectLatency), .TagW(2 * CoordW)) u_detect (
    .clk_i, .rst_ni, .thresh_hi_i, .thresh_lo_i,
    .in_valid_i(w9_valid && detect_ready), .in_ready_o(detect_in_ready),
    .region_i(w9_win), .tag_i({w9_y, w9_x}),
    .out_valid_o(det_valid), .out_ready_i(detect_take),
    .corner_o(fast_corner), .strong_o(fast_strong), .smooth_o(smooth_pixels), .tag_o(pos_data)
  );

  eslam_harris_lanes #(.Lanes(Lanes)) u_harris (
    .clk_i, .rst_ni,
    .in_valid_i(w9_valid && detect_ready), .in_ready_o(harris_in_ready),
    .region_i(w9_win), .in_row_start_i(w9_row_start),
    .out_valid_o(harris_valid), .out_ready_i(detect_take),
    .score_o(harris_score), .full_o(harris_full)
  );

  // Join: the two move in lockstep; take only when both are valid.
  logic [CoordW-1:0]   det_x, det_y;
  logic [34*Lanes-1:0] keys;
  logic                key_ready, sm_ready, split_ready;

  assign detect_valid = det_valid && harris_valid;
  assign split_ready  = key_ready && sm_ready;
  assign detect_take  = detect_valid && split_ready;
  assign det_x        = pos_data[CoordW-1:0];
  assign det_y        = pos_data[2*CoordW-1:CoordW];

  for (genvar k = 0; k < Lanes; k++) begin : gen_key
    // Candidates: FAST corners at Border - 1 .. W - Border (docs/spec.md, 2).
    logic [CoordW-1:0] x;
    logic              candidate;
    assign x         = det_x + CoordW'(k);
    assign candidate = fast_corner[k] && harris_full[k] &&
                       (x >= CoordW'(Border - 1)) && (x <= x_hi_q) &&
                       (det_y >= CoordW'(Border - 1)) && (det_y <= y_hi_q);
    assign keys[34*k +: 34] = {candidate, fast_strong[k], harris_score[32*k +: 32]};
  end

  // ----------------------------------------------------- Score Cache and NMS
  logic                nms_valid, nms_ready;
  logic [Lanes-1:0]    nms_inside, nms_survive, nms_strong;
  logic [32*Lanes-1:0] nms_score;
  logic [CoordW-1:0]   nms_cx, nms_cy;   // lane 0's centre, key-stream coordinates

  eslam_nms_lanes #(.Lanes(Lanes), .MaxWidth(MaxWidth), .CoordW(CoordW)) u_nms (
    .clk_i, .rst_ni, .start_i, .width_i(sub_w),
    .in_valid_i(detect_valid && sm_ready), .in_ready_o(key_ready), .in_keys_i(keys),
    .out_valid_o(nms_valid), .out_ready_i(nms_ready),
    .valid_o(nms_inside), .survive_o(nms_survive), .strong_o(nms_strong), .score_o(nms_score),
    .x_o(nms_cx), .y_o(nms_cy)
  );

  // Survivors in the feature area wait for their descriptor window: at most
  // one lane of a beat survives (its neighbour would be suppressed).
  localparam int SurvW = 2 * CoordW + 33;
  logic             keep_survivor, fifo_push_ready, fifo_pop_valid, fifo_pop_ready;
  logic [SurvW-1:0] fifo_push_data, fifo_pop_data;
  logic [$clog2(FifoDepth+1):0] fifo_count;
  logic             fifo_behind;
  logic [CoordW-1:0] nms_y;
  logic [Lanes-1:0]  keep_lane;

  assign nms_y = nms_cy + CoordW'(4);
  for (genvar k = 0; k < Lanes; k++) begin : gen_keep
    logic [CoordW-1:0] x;
    assign x            = nms_cx + CoordW'(4 + k);
    assign keep_lane[k] = nms_inside[k] && nms_survive[k] &&
                          (x >= CoordW'(Border)) && (x < x_hi_q) &&
                          (nms_y >= CoordW'(Border)) && (nms_y < y_hi_q);
  end

  // The surviving lane's {strong, score, y, x}, x and y in the window
  // stream's coordinates (the level's minus 4).
  always_comb begin
    keep_survivor  = 1'b0;
    fifo_push_data = '0;
    for (int k = 0; k < Lanes; k++) begin
      if (keep_lane[k]) begin
        keep_survivor  = 1'b1;
        fifo_push_data = {nms_strong[k], nms_score[32*k +: 32], nms_cy, nms_cx + CoordW'(k)};
      end
    end
  end

  // The FIFO is never full (a_survivors_fit): its ready, a register, holds
  // the NMS without the keep test in the path of the key stream (issue 16).
  // The survivor is pushed from a register, so that the keep test (the lane's
  // border compares and select) and the FIFO's count do not share a cycle.
  logic             push_q;
  logic [SurvW-1:0] push_data_q;
  assign nms_ready = fifo_push_ready;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      push_q <= 1'b0;
    end else begin
      push_q <= !start_i && nms_valid && nms_ready && keep_survivor;
    end
  end

  always_ff @(posedge clk_i) begin
    if (nms_valid && nms_ready && keep_survivor) begin
      push_data_q <= fifo_push_data;
    end
  end

  eslam_sync_fifo #(.Width(SurvW), .Depth(FifoDepth)) u_survivors (
    .clk_i, .rst_ni, .clear_i(start_i),
    .push_valid_i(push_q), .push_ready_o(fifo_push_ready),
    .push_data_i(push_data_q),
    .pop_valid_o(fifo_pop_valid), .pop_ready_i(fifo_pop_ready), .pop_data_o(fifo_pop_data),
    .count_o(fifo_count), .behind_o(fifo_behind)
  );

  // --------------------------------- Smoothened Image Cache, moments, BRIEF
  localparam int Cols31 = 30 + Lanes;
  logic                   w31_valid, w31_ready, w31_row_start;
  logic [31*Cols31*8-1:0] w31_win;
  logic [Lanes-1:0]       w31_full;
  logic [CoordW-1:0]      w31_x, w31_y, w31_col;

  eslam_wide_window_buffer #(
    .Size(31), .DataW(8), .Lanes(Lanes), .MaxWidth(MaxWidth), .CoordW(CoordW), .EmitPartial(1)
  ) u_smooth_cache (
    .clk_i, .rst_ni, .start_i, .width_i(sub_w),
    .in_valid_i(detect_valid && key_ready), .in_ready_o(sm_ready), .in_data_i(smooth_pixels),
    .out_valid_o(w31_valid), .out_ready_i(w31_ready), .win_o(w31_win),
    .x_o(w31_x), .y_o(w31_y), .row_start_o(w31_row_start), .col_o(w31_col), .full_o(w31_full)
  );

  logic mom_in_ready, desc_valid, desc_take, mom_valid;
  logic [Lanes-1:0]    brief_in_ready, brief_valid;
  logic [22*Lanes-1:0] m10s, m01s;
  logic [Lanes-1:0]    mom_full;
  logic [CoordW-1:0]   mom_x, mom_y;
  logic [256*Lanes-1:0] raws;

  assign w31_ready = mom_in_ready && (&brief_in_ready);

  localparam int MomentsLatency = 8;   // eslam_moments_lanes'

  eslam_moments_lanes #(.Lanes(Lanes), .CoordW(CoordW)) u_moments (
    .clk_i, .rst_ni,
    .in_valid_i(w31_valid && w31_ready), .in_ready_o(mom_in_ready), .win_i(w31_win),
    .row_start_i(w31_row_start), .full_i(w31_full), .col_i(w31_col), .y_i(w31_y),
    .out_valid_o(mom_valid), .out_ready_i(desc_take),
    .m10_o(m10s), .m01_o(m01s), .full_o(mom_full), .x_o(mom_x), .y_o(mom_y)
  );

  for (genvar k = 0; k < Lanes; k++) begin : gen_brief
    // Lane k's 31x31 window: pixel (dx, dy) at [8 * ((dy + 15) * 31 + dx + 15) +: 8].
    logic [7687:0] win31;
    always_comb begin
      for (int r = 0; r < 31; r++) begin
        for (int c = 0; c < 31; c++) begin
          win31[8 * (r * 31 + c) +: 8] = w31_win[8 * (r * Cols31 + k + c) +: 8];
        end
      end
    end

    eslam_brief_computing #(.Latency(MomentsLatency)) u_brief (
      .clk_i, .rst_ni,
      .in_valid_i(w31_valid && w31_ready), .in_ready_o(brief_in_ready[k]), .win_i(win31),
      .out_valid_o(brief_valid[k]), .out_ready_i(desc_take), .raw_o(raws[256*k +: 256])
    );
  end

  assign desc_valid = mom_valid && (&brief_valid);

  // ------------------------------------------ merge windows with survivors
  // The window beat (lane 0's centre) and the FIFO head, in window-stream
  // coordinates (level - 4); the head's lane is its column less lane 0's.
  logic [CoordW-1:0] wx, wy, hx, hy, hd;
  logic [LaneW-1:0]  hk;
  logic              head_strong;
  logic [31:0]       head_score;
  logic              match, head_after, emit, fetching, rec_fifo_ready;
  logic signed [21:0] sel_m10, sel_m01;
  logic [255:0]      sel_raw;

  assign wx          = mom_x;
  assign wy          = mom_y;
  assign hx          = fifo_pop_data[CoordW-1:0];
  assign hy          = fifo_pop_data[2*CoordW-1:CoordW];
  assign head_score  = fifo_pop_data[2*CoordW +: 32];
  assign head_strong = fifo_pop_data[2*CoordW + 32];
  // hd: the head's column less lane 0's, as a signed number (|hd| < 2^(CoordW-1)).
  assign hd          = hx - wx;
  assign hk          = (Lanes > 1) ? LaneW'(hd) : '0;
  assign match       = fifo_pop_valid && (hy == wy) && !hd[CoordW-1] &&
                       (hd < CoordW'(Lanes)) && mom_full[hk];
  assign head_after  = fifo_pop_valid &&
                       ((hy > wy) || ((hy == wy) && !hd[CoordW-1] && (hd >= CoordW'(Lanes))));

  always_comb begin
    sel_m10 = m10s[22*hk +: 22];
    sel_m01 = m01s[22*hk +: 22];
    sel_raw = raws[256*hk +: 256];
  end

  // A beat's window is dropped unless it is full and the survivor at its
  // centre is the FIFO head, which then goes with it into the record FIFO
  // (at most one survivor a beat). Every beat waits while the survivor FIFO
  // fetches its next word or the record FIFO is full: registers only, so
  // that neither the head comparison nor the record path's ready reaches the
  // window stream (issue 16). No two survivors are neighbours, so the next
  // head is in place before the beat that could match it.
  assign fetching  = !fifo_pop_valid && fifo_behind;
  assign desc_take = desc_valid && rec_fifo_ready && !fetching;
  // A head behind the windows cannot happen (a_head_not_behind); if it did,
  // popping it with the beat keeps the stream going instead of hanging.
  assign emit           = desc_take && match;
  assign fifo_pop_ready = desc_take && (|mom_full) && fifo_pop_valid && !head_after;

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
    .push_data_i({sel_m10, sel_m01, sel_raw, head_strong, head_score, hy + CoordW'(4),
                  hx + CoordW'(4)}),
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
  // Descriptor beats in a frame: every beat of the rows 30 .. sub_h - 1.
  // NMS results in a frame: one beat per Score Cache beat, rows 1 .. sub_h -
  // 2; the last one leaves with the last key, so the Image
  // Cache, the detect pipeline, the Score Cache and the NMS are then empty.
  // For sub_h > 30 the last descriptor window comes later still (its path is
  // longer, and it is never ahead of the keys); for sub_h <= 30 there is none,
  // and only this count keeps frame_done_o low while keys are in flight.
  // Each count is a raster position (eslam_raster_counter: no multiplier
  // for W x H, issue 16): a stream is done when its row reaches its height.
  logic [7:0]          in_flight_q;   // records between the merge and the output
  logic                started_q;
  logic [CoordW-1:0]   pix_row, score_row, win_row;
  logic [CoordW-1:0]   pix_beats, nms_beats, win_beats;   // beats a row (the counters sample them at start_i)
  logic                pixels_done, scores_done, windows_done, score_step;
  logic [3*CoordW-1:0] unused_cols;
  logic [2:0]          unused_ends;

  // Beats a row: of the image; of the Score Cache's windows (eslam_wide_window_buffer
  // emits the beats with a lane whose window reaches no column left of 0:
  // all but the first 2 / Lanes of a row); of the smoothed window stream.
  assign pix_beats = beats_of(width_i);
  assign nms_beats = beats_of(sub_w) - CoordW'(2 / Lanes);
  assign win_beats = beats_of(sub_w);

  eslam_raster_counter #(.CoordW(CoordW)) u_pixels_in (
    .clk_i, .rst_ni, .start_i, .step_i(in_valid_i && in_ready_o), .width_i(pix_beats),
    .x_o(unused_cols[0 +: CoordW]), .y_o(pix_row), .row_end_o(unused_ends[0])
  );
  eslam_raster_counter #(.CoordW(CoordW)) u_scores_out (
    .clk_i, .rst_ni, .start_i, .step_i(score_step), .width_i(nms_beats),
    .x_o(unused_cols[CoordW +: CoordW]), .y_o(score_row), .row_end_o(unused_ends[1])
  );
  eslam_raster_counter #(.CoordW(CoordW)) u_windows_out (
    .clk_i, .rst_ni, .start_i, .step_i(desc_valid && desc_take), .width_i(win_beats),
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
  assign unused_outputs = ^{w9_col, w9_full, w31_x, unused_cols, fifo_count, unused_ends};

`ifndef SYNTHESIS
  // A survivor always finds its window: the head never falls behind the windows.
  a_head_not_behind: assert property (@(posedge clk_i) disable iff (!rst_ni)
      desc_valid && (|mom_full) && fifo_pop_valid |-> match || head_after);
  // The survivor FIFO is never full when a survivor comes (the bound above).
  a_survivors_fit: assert property (@(posedge clk_i) disable iff (!rst_ni)
      push_q |-> fifo_push_ready);
  // No NMS result beyond the frame's count (frame_done_o would be early).
  a_scores_counted: assert property (@(posedge clk_i) disable iff (!rst_ni)
      nms_valid && nms_ready && !start_i |-> !scores_done);
`endif

endmodule
