// eslam_orb_extractor: the ORB Extractor with its AXI Interface and Image
// Resizing (paper Fig. 3 and 4): one start extracts the N best ORB features of
// a grey image in memory and writes their records to a result buffer.
//
// Job:        checks the setup, then for each pyramid level l = 0..3:
//             the AXI read master streams level l (level 0 from the image,
//             levels 1..3 from the scratch buffer) into the feature pipeline
//             and, for l < 3, into the Image Resizing module, whose level l+1
//             the row packer and the AXI write master store in the scratch
//             buffer while level l is processed. Every record goes to the
//             heap, which keeps the best n, each in a slot 0..n-1; every
//             record it keeps is written, as it is kept, to its slot of
//             [result_base, result_base + result_size) as a 48-byte record
//             (6 little-endian 64-bit words, eslam_axi_record_writer), never
//             beyond it, so at the end slot k holds the k-th kept record in
//             no defined order (docs/spec.md, 10; the driver ranks them).
//             Each record kept also shows its descriptor and slot on desc_*
//             for one cycle (the paper's "descriptors delivered to the BRIEF
//             Matcher": a slot shown twice holds the later one), whether or
//             not the buffer had room for it; desc_count_o is the number
//             kept once done_o.
//             Scratch layout: level l (l = 1..3) at scratch_base + off_l, rows
//             of stride S_l = W_l rounded up to 8 bytes, off_1 = 0,
//             off_{l+1} = off_l + S_l H_l; it needs off_3 + S_3 H_3 bytes.
//             Errors (error_o bits, docs/spec.md and eslam_pkg REG_* map):
//             0 BAD_SIZE (width not 64..1280 or height not 64..1024),
//             1 BAD_ALIGN (image base or stride, scratch or result base or
//             size not a multiple of 8, or stride < width), 2 BAD_N (not
//             1..MAX_FEATURES), 3 BAD_THRESHOLD (fallback > main), 4 AXI read
//             error, 5 AXI write error, 6 RESULT_TRUNCATED (the buffer holds
//             fewer records than were kept: it holds slots 0..room - 1),
//             8 SCRATCH_TOO_SMALL, 9 BAD_RANGE
//             (scratch or result base + size above 2^32 at setup, or the
//             image rows reaching past 2^32 when read). A setup error
//             ends the run at once with no bus traffic; an AXI error ends it
//             after the masters have drained (the records not yet written
//             are dropped, FEATURE_COUNT 0).
//             Lanes (1, 2 or 4) pixels a clock: the AXI read master gives
//             beats of Lanes pixels (PadLast: a row of ceil(W / Lanes) beats,
//             the last padded with the next bytes of its 8-byte beat), which
//             the level pipeline, the resizer and the row packer take one a
//             clock.
// Latency:    about 771,000 / Lanes cycles for 640x480 (levels in
//             sequence) and the last records' writes (test_orb_extractor,
//             read latency 40, no stalls, prints it).
// Throughput: one run at a time; start_i while busy is ignored (and reported
//             by the register file).
// Stalls:     any AXI stall holds the pixel stream; nothing is dropped.
`include "eslam_registers.svh"

module eslam_orb_extractor #(
  parameter int Lanes = 1   // pixels a clock through the level pipeline: 1, 2 or 4 (issue 17)
) (
  input  logic        clk_i,
  input  logic        rst_ni,

  input  logic        start_i,
  input  logic [31:0] image_base_i,
  input  logic [31:0] image_stride_i,
  input  logic [11:0] image_width_i,
  input  logic [11:0] image_height_i,
  input  logic [31:0] scratch_base_i,
  input  logic [31:0] scratch_size_i,
  input  logic [31:0] result_base_i,
  input  logic [31:0] result_size_i,
  input  logic [7:0]  thresh_hi_i,
  input  logic [7:0]  thresh_lo_i,
  input  logic [11:0] max_features_i,

  output logic        busy_o,
  output logic        done_o,           // one cycle at the end of a run
  output logic [9:0]  error_o,          // flags of the last run (held until the next start)
  output logic [31:0] feature_count_o,  // records written by the last run
  output logic [31:0] cycles_o,         // clock cycles of the last run, start to done

  // The kept features' descriptors, to the BRIEF Matcher (no back-pressure).
  output logic        desc_valid_o,
  output logic [255:0] desc_o,
  output logic [39:0] desc_pos_o,       // ... and their records' {level, y, x}
  output logic [$clog2(eslam_pkg::MAX_FEATURES)-1:0] desc_slot_o,   // ... and slots
  output logic [$clog2(eslam_pkg::MAX_FEATURES+1)-1:0] desc_count_o, // records kept (once done_o)

  // AXI4 master (64-bit data); the read and write channels are independent.
  output eslam_pkg::axi_req_t axi_req_o,
  input  eslam_pkg::axi_rsp_t axi_rsp_i
);

  localparam int CoordW = 11;
  localparam int NW     = $clog2(eslam_pkg::MAX_FEATURES + 1);

  typedef enum logic [3:0] {
    StIdle, StSize, StCheck, StLevelStart, StLevelRun,
    StFlush, StAbort, StDone
  } state_e;

  state_e state_d, state_q;

  // ------------------------------------------------------- latched setup
  logic [31:0] img_base_q, img_stride_q, scr_base_q, scr_size_q, res_base_q, res_size_q;
  logic [11:0] n_q;
  logic [7:0]  t_hi_q, t_lo_q;
  logic [4*CoordW-1:0] w_q, h_q, s_q;  // level l at [CoordW*l +: CoordW] (eslam_level_sizes)
  logic [127:0] off_q;            // scratch offset of level l (l >= 1) at [32*l +: 32]
  logic [127:0] bytes_q;          // scratch bytes of level l (l >= 1) at [32*l +: 32]
  logic         sizes_done;
  logic [31:0] need_now;
  logic [1:0]  level_q;
  logic [9:0]  err_d, err_q;
  logic [31:0] count_d, count_q;

  // --------------------------------------------------------- datapath
  localparam int CntW = $clog2(Lanes + 1);
  logic rd_start, rd_busy, rd_done, rd_error, rd_range, rd_valid, rd_ready;
  logic [8*Lanes-1:0] rd_data;   // a beat of Lanes pixels (the last of a row padded)
  logic [31:0] rd_base, rd_stride;

  logic wr_start, wr_busy, wr_done, wr_error, wr_overflow, wr_valid, wr_ready, wr_last;
  logic [63:0] wr_data;
  logic [31:0] wr_base, wr_size, wr_words;

  logic fp_start, fp_in_valid, fp_in_ready, fp_out_valid, fp_out_ready, fp_done;
  logic [383:0] fp_rec;

  logic rs_start, rs_in_valid, rs_in_ready, rs_out_valid, rs_out_ready;
  logic [8*Lanes-1:0] rs_data;
  logic [CntW-1:0]    rs_count;
  logic [CoordW-1:0] rs_next_w, rs_next_h;   // the level the resizer makes

  logic pk_start, pk_valid, pk_ready, pk_last;
  logic [63:0] pk_data;

  eslam_pkg::axi_req_t rd_req, wr_req, rdwr_req, rec_req;
  eslam_pkg::axi_rsp_t rd_rsp, wr_rsp, rdwr_rsp, rec_rsp;

  localparam int SlotW = $clog2(eslam_pkg::MAX_FEATURES);
  logic hp_start, hp_flush, hp_in_valid, hp_in_ready, hp_kept_valid, hp_kept_ready, hp_done;
  eslam_pkg::feature_rec_t hp_in_rec, hp_kept_rec;
  logic [SlotW-1:0] hp_slot;
  logic [NW-1:0] hp_count;

  logic rw_start, rw_abort, rw_busy, rw_error, rw_overflow;
  logic [SlotW:0] rw_slots;

  logic resize;   // this level also makes the next one
  assign resize = level_q != 2'd3;

  // The current and the next level's extents and scratch place, in registers
  // loaded by a 4-way select on the level the next cycle has (level_d): the
  // select and the level sizes' wiring are then no part of the pixel stream's
  // ready paths (issue 16). The sizes are final from sizes_done on, the level
  // changes only from StIdle and StLevelRun, and every user reads them from
  // StLevelStart on, so the registers always belong to level_q.
  logic [1:0]        level_d, level_d_next;
  logic [CoordW-1:0] cur_w, cur_h, nxt_w, nxt_h;
  logic [31:0]       cur_off, nxt_off, nxt_bytes, cur_stride;
  assign level_d_next = level_d + 2'd1;
  always_ff @(posedge clk_i) begin
    for (int l = 0; l < 4; l++) begin
      if (level_d == 2'(l)) begin
        cur_w      <= w_q[CoordW*l +: CoordW];
        cur_h      <= h_q[CoordW*l +: CoordW];
        cur_off    <= off_q[32*l +: 32];
        cur_stride <= 32'(s_q[CoordW*l +: CoordW]);
      end
      if (level_d_next == 2'(l)) begin
        nxt_w     <= w_q[CoordW*l +: CoordW];
        nxt_h     <= h_q[CoordW*l +: CoordW];
        nxt_off   <= off_q[32*l +: 32];
        nxt_bytes <= bytes_q[32*l +: 32];
      end
    end
  end

  eslam_axi_read_master #(.CoordW(CoordW), .OutBytes(Lanes), .PadLast(1)) u_axi_read (
    .clk_i, .rst_ni, .start_i(rd_start), .base_i(rd_base), .stride_i(rd_stride),
    .width_i(cur_w), .height_i(cur_h),
    .busy_o(rd_busy), .done_o(rd_done), .error_o(rd_error), .range_o(rd_range),
    .out_valid_o(rd_valid), .out_ready_i(rd_ready), .out_data_o(rd_data),
    .axi_req_o(rd_req), .axi_rsp_i(rd_rsp)
  );

  assign rd_base   = (level_q == 2'd0) ? img_base_q : scr_base_q + cur_off;
  assign rd_stride = (level_q == 2'd0) ? img_stride_q : cur_stride;

  // The pixel stream feeds the feature pipeline and, below level 3, the resizer.
  // After an AXI error (StAbort) the pixels still in the read master are
  // dropped, so it drains and goes idle whatever the stalled datapath holds
  // (the next start clears the datapath).
  // The pipeline takes its pixels through a small FIFO whose ready is a
  // register, so that the pipeline's ready chain ends there and does not
  // reach the read master (issue 16); start clears it (after an abort).
  logic drop_pixels, sk_ready, sk_push;
  logic [8*Lanes-1:0] fp_in_data;
  logic [2:0] sk_count;
  logic       unused_sk_count, sk_behind;
  assign drop_pixels = state_q == StAbort;
  assign sk_push     = rd_valid && !drop_pixels && (!resize || rs_in_ready);
  assign rs_in_valid = rd_valid && !drop_pixels && resize && sk_ready;
  assign rd_ready    = drop_pixels || (sk_ready && (!resize || rs_in_ready));

  eslam_sync_fifo #(.Width(8 * Lanes), .Depth(2)) u_pixels (
    .clk_i, .rst_ni, .clear_i(fp_start),
    .push_valid_i(sk_push), .push_ready_o(sk_ready), .push_data_i(rd_data),
    .pop_valid_o(fp_in_valid), .pop_ready_i(fp_in_ready), .pop_data_o(fp_in_data),
    .count_o(sk_count), .behind_o(sk_behind)
  );
  assign unused_sk_count = ^{sk_count, sk_behind};

  eslam_feature_pipeline #(.CoordW(CoordW), .Lanes(Lanes)) u_pipeline (
    .clk_i, .rst_ni, .start_i(fp_start),
    .width_i(cur_w), .height_i(cur_h), .level_i(level_q),
    .thresh_hi_i(t_hi_q), .thresh_lo_i(t_lo_q),
    .in_valid_i(fp_in_valid), .in_ready_o(fp_in_ready), .in_data_i(fp_in_data),
    .out_valid_o(fp_out_valid), .out_ready_i(fp_out_ready), .out_rec_o(fp_rec),
    .frame_done_o(fp_done)
  );

  eslam_image_resizer #(.CoordW(CoordW), .Lanes(Lanes)) u_resizer (
    .clk_i, .rst_ni, .start_i(rs_start), .width_i(cur_w),
    .next_width_i(rs_next_w), .next_height_i(rs_next_h),
    .in_valid_i(rs_in_valid), .in_ready_o(rs_in_ready), .in_data_i(rd_data),
    .out_valid_o(rs_out_valid), .out_ready_i(rs_out_ready), .out_data_o(rs_data),
    .out_count_o(rs_count)
  );

  eslam_row_packer #(.CoordW(CoordW), .Lanes(Lanes)) u_packer (
    .clk_i, .rst_ni, .start_i(pk_start), .width_i(rs_next_w), .height_i(rs_next_h),
    .in_valid_i(rs_out_valid), .in_ready_o(rs_out_ready), .in_data_i(rs_data),
    .in_count_i(rs_count),
    .out_valid_o(pk_valid), .out_ready_i(pk_ready), .out_data_o(pk_data), .out_last_o(pk_last)
  );

  assign hp_in_rec    = fp_rec;
  assign hp_in_valid  = fp_out_valid;
  assign fp_out_ready = hp_in_ready;

  eslam_heap u_heap (
    .clk_i, .rst_ni, .start_i(hp_start), .n_i(NW'(n_q)), .flush_i(hp_flush),
    .in_valid_i(hp_in_valid), .in_ready_o(hp_in_ready), .in_rec_i(hp_in_rec),
    .kept_valid_o(hp_kept_valid), .kept_ready_i(hp_kept_ready), .kept_rec_o(hp_kept_rec),
    .kept_slot_o(hp_slot), .done_o(hp_done), .count_o(hp_count)
  );

  // Every kept record goes to its slot of the result buffer as it is kept,
  // and to the matcher.
  eslam_axi_record_writer #(.SlotW(SlotW)) u_records (
    .clk_i, .rst_ni, .start_i(rw_start), .base_i(res_base_q), .size_i(res_size_q),
    .abort_i(rw_abort), .busy_o(rw_busy), .error_o(rw_error), .overflow_o(rw_overflow),
    .slots_o(rw_slots),
    .in_valid_i(hp_kept_valid), .in_ready_o(hp_kept_ready), .in_rec_i(hp_kept_rec),
    .in_slot_i(hp_slot),
    .axi_req_o(rec_req), .axi_rsp_i(rec_rsp)
  );
  assign rw_start = hp_start;
  assign rw_abort = state_q == StAbort;

  assign desc_valid_o = hp_kept_valid && hp_kept_ready;
  assign desc_o       = hp_kept_rec.descriptor;
  assign desc_pos_o   = hp_kept_rec[39:0];
  assign desc_slot_o  = hp_slot;
  assign desc_count_o = hp_count;

  // The write master's stream: the packer while levels run, a dummy last
  // word to close it after an error.
  always_comb begin
    wr_valid = 1'b0;
    wr_data  = 64'd0;
    wr_last  = 1'b0;
    pk_ready = 1'b0;
    unique case (state_q)
      StLevelStart, StLevelRun: begin
        wr_valid = pk_valid;
        wr_data  = pk_data;
        wr_last  = pk_last;
        pk_ready = wr_ready;
      end
      StAbort: begin
        wr_valid = wr_busy;
        wr_last  = 1'b1;
      end
      default: ;
    endcase
  end

  eslam_axi_write_master u_axi_write (
    .clk_i, .rst_ni, .start_i(wr_start), .base_i(wr_base), .size_i(wr_size),
    .busy_o(wr_busy), .done_o(wr_done), .error_o(wr_error), .overflow_o(wr_overflow),
    .words_written_o(wr_words),
    .in_valid_i(wr_valid), .in_ready_o(wr_ready), .in_data_i(wr_data), .in_last_i(wr_last),
    .axi_req_o(wr_req), .axi_rsp_i(wr_rsp)
  );

  eslam_axi_rw_join u_axi_join (
    .rd_req_i(rd_req), .rd_rsp_o(rd_rsp), .wr_req_i(wr_req), .wr_rsp_o(wr_rsp),
    .axi_req_o(rdwr_req), .axi_rsp_i(rdwr_rsp)
  );

  // The pixels and levels (port 0) and the records (port 1) share the port.
  eslam_axi_arbiter u_axi_arb (
    .clk_i, .rst_ni,
    .slv0_req_i(rdwr_req), .slv0_rsp_o(rdwr_rsp), .slv1_req_i(rec_req), .slv1_rsp_o(rec_rsp),
    .mst_req_o(axi_req_o), .mst_rsp_i(axi_rsp_i)
  );

  // Scratch target of the level being made.
  assign wr_base = scr_base_q + nxt_off;
  assign wr_size = nxt_bytes;

  // --------------------------------------------------------- control
  logic level_finished;
  assign level_finished = rd_done && fp_done && (!resize || wr_done);

  always_comb begin
    state_d  = state_q;
    rd_start = 1'b0;
    wr_start = 1'b0;
    fp_start = 1'b0;
    rs_start = 1'b0;
    pk_start = 1'b0;
    hp_start = 1'b0;
    hp_flush = 1'b0;
    unique case (state_q)
      StIdle:  if (start_i) state_d = StSize;
      StSize:  if (sizes_done) state_d = StCheck;
      StCheck: begin
        if (err_q != 10'd0 || need_now > scr_size_q) begin
          state_d = StDone;
        end else begin
          hp_start = 1'b1;
          state_d  = StLevelStart;
        end
      end
      StLevelStart: begin
        rd_start = 1'b1;
        fp_start = 1'b1;
        if (resize) begin
          rs_start = 1'b1;
          pk_start = 1'b1;
          wr_start = 1'b1;
        end
        state_d = StLevelRun;
      end
      StLevelRun: begin
        if (rd_error || wr_error || rw_error) begin
          state_d = StAbort;
        end else if (level_finished) begin
          if (resize) begin
            state_d = StLevelStart;
          end else begin
            hp_flush = 1'b1;
            state_d  = StFlush;
          end
        end
      end
      StFlush: begin
        // The heap's last records, then their writes.
        if (hp_done && !rw_busy) begin
          state_d = StDone;
        end
      end
      StAbort:   if (!rd_busy && !wr_busy && !rw_busy) state_d = StDone;
      StDone:    state_d = StIdle;
      default:   state_d = StIdle;
    endcase
  end

  always_comb begin
    level_d = level_q;
    if (state_q == StIdle && start_i) begin
      level_d = 2'd0;
    end else if (state_q == StLevelRun && level_finished && resize && !rd_error && !wr_error &&
                 !rw_error) begin
      level_d = level_q + 2'd1;
    end
  end

  always_comb begin
    err_d   = err_q;
    count_d = count_q;
    unique case (state_q)
      StIdle: begin
        if (start_i) begin
          err_d   = 10'd0;
          count_d = 32'd0;
          if (image_width_i < 12'd64 || image_width_i > 12'd1280 ||
              image_height_i < 12'd64 || image_height_i > 12'd1024) begin
            err_d[0] = 1'b1;
          end
          if (image_base_i[2:0] != 3'd0 || image_stride_i[2:0] != 3'd0 ||
              image_stride_i < 32'(image_width_i) ||
              scratch_base_i[2:0] != 3'd0 || result_base_i[2:0] != 3'd0 ||
              result_size_i[2:0] != 3'd0) begin
            err_d[1] = 1'b1;
          end
          if (max_features_i == 12'd0 || max_features_i > 12'(eslam_pkg::MAX_FEATURES)) begin
            err_d[2] = 1'b1;
          end
          if (thresh_lo_i > thresh_hi_i) begin
            err_d[3] = 1'b1;
          end
          if (eslam_pkg::past_top(scratch_base_i, scratch_size_i) ||
              eslam_pkg::past_top(result_base_i, result_size_i)) begin
            err_d[9] = 1'b1;
          end
        end
      end
      StCheck: begin
        // Only a supported size has a meaningful scratch need.
        if (need_now > scr_size_q && !err_q[0]) begin
          err_d[8] = 1'b1;
        end
      end
      StLevelRun, StAbort: begin
        if (rd_error && !rd_range) err_d[4] = 1'b1;
        if (rd_error && rd_range) err_d[9] = 1'b1;
        if (wr_error || rw_error) err_d[5] = 1'b1;
      end
      StFlush: begin
        // The records in the buffer: slots 0..min(kept, room) - 1.
        if (hp_done && !rw_busy) begin
          if (rw_error) begin
            err_d[5] = 1'b1;
          end else begin
            count_d = 32'(rw_slots);
          end
          if (rw_overflow) err_d[6] = 1'b1;
        end
      end
      default: ;
    endcase
  end

  `ESLAM_FF(state_q, state_d, StIdle)
  `ESLAM_FF(level_q, level_d, 2'd0)
  `ESLAM_FF(err_q, err_d, 10'd0)
  `ESLAM_FF(count_q, count_d, 32'd0)

  // The setup, latched at the start (the level sizes: u_sizes below).
  always_ff @(posedge clk_i) begin
    unique case (state_q)
      StIdle: begin
        if (start_i) begin
          img_base_q   <= image_base_i;
          img_stride_q <= image_stride_i;
          scr_base_q   <= scratch_base_i;
          scr_size_q   <= scratch_size_i;
          res_base_q   <= result_base_i;
          res_size_q   <= result_size_i;
          n_q          <= max_features_i;
          t_hi_q       <= thresh_hi_i;
          t_lo_q       <= thresh_lo_i;
        end
      end
      default: ;
    endcase
  end

  // The level extents, their scratch offsets and sizes, and the bytes the
  // levels 1..3 need, computed in the StSize cycles.
  assign rs_next_w = nxt_w;
  assign rs_next_h = nxt_h;

  eslam_level_sizes #(.CoordW(CoordW)) u_sizes (
    .clk_i, .rst_ni, .start_i(state_q == StIdle && start_i),
    .width_i(CoordW'(image_width_i)), .height_i(CoordW'(image_height_i)),
    .done_o(sizes_done), .width_o(w_q), .height_o(h_q), .stride_o(s_q), .bytes_o(bytes_q), .offset_o(off_q),
    .need_o(need_now)
  );

  eslam_run_cycles u_run (
    .clk_i, .rst_ni, .start_i, .idle_i(state_q == StIdle), .done_i(state_q == StDone),
    .busy_o, .done_o, .cycles_o
  );

  assign error_o         = err_q;
  assign feature_count_o = count_q;

  logic unused_setup;
  assign unused_setup = ^{n_q[11], wr_overflow, wr_words};

endmodule
