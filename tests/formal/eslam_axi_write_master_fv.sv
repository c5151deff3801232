// eslam_axi_write_master_fv: the formal properties of eslam_axi_write_master
// (tests/formal/README.md; issue 21). Bound into the design (the bind below,
// applied by tests/formal/formal.py: Yosys 0.23 parses `bind` but does not
// apply it), so it sees the ports and, for the induction invariants only, the
// internal state by name.
//
// Environment (assume, on the inputs only): reset in the first cycle, then
// none; a B response only for a burst whose AW and whose WLAST beat were both
// accepted (AXI4 A3.3.1). start_i, base_i, size_i, the stream, AWREADY and
// WREADY, BRESP and BID are free in every cycle.
//
// Guarantees (assert, on the ports), for every job started while idle with
// the buffer [B, B + S) latched at start_i:
//   a_aw_in_buffer   every byte of every burst, AWADDR .. AWADDR + 8 (AWLEN + 1) - 1,
//                    is B + i (mod 2^32) with i < S
//   a_aw_no_wrap     ... and below 2^32, no wrap to address 0:
//                    B <= AWADDR and AWADDR + 8 (AWLEN + 1) <= B + S
//   a_aw_4k          no burst crosses a 4 KiB boundary
//   a_aw_legal       AWLEN <= 15 (AXI3), AWSIZE 3, AWBURST INCR, AWADDR on a beat, ID 0;
//                    WSTRB all ones
//   a_aw_stable, a_w_stable   VALID held until READY, the payload stable
//   a_w_after_aw     a W beat only for a burst whose AW was offered
//   a_wlast          WLAST exactly on beat AWLEN + 1 of its burst (so the W beats
//                    number the sum of AWLEN + 1)
//   a_outstanding    AWs offered or accepted without B <= MaxBursts
//   a_idle_drained   not busy: no AW or W offered, every burst's W beats sent
//                    and its B back; done_o only then
//   a_done, a_error  done_o and error_o equal their reference (done at the end of
//                    every job; error at a misaligned B or S, a cycle after the
//                    start at B + S above 2^32, or at a BRESP other than OKAY, and
//                    never otherwise), both held until the next start
//   a_bad_job_quiet  a misaligned job, or one past 2^32, makes no bus traffic
//   a_no_read, a_b_ready   AR idle, BREADY high
// Internal invariants (a_inv_*): the relations between the design's burst queue,
// address and counters and the references above that make the properties
// inductive; they are proved like the rest.
module eslam_axi_write_master_fv #(
  parameter int MaxBursts = 4,
  parameter int FifoDepth = 32
) (
  // The design's ports.
  input logic                clk_i, rst_ni, start_i, busy_o, done_o, error_o,
  input logic [31:0]         base_i, size_i,
  input eslam_pkg::axi_req_t axi_req_o,
  input eslam_pkg::axi_rsp_t axi_rsp_i,
  // Internal state (invariants only).
  input logic                       full_q, w_valid_q, w_last_q, stale_q, started_q,
  input logic [1:0]                 state_q,
  input logic [3:0]                 w_beat_q,
  input logic [4:0]                 to_4k_q,
  input logic [28:0]                capacity_q, accepted_q,
  input logic [31:0]                addr_q,
  input logic [32:0]                end_q,
  input logic [$clog2(FifoDepth):0] uncommitted_q, wr_ptr_q, rd_ptr_q,
  input logic [$clog2(MaxBursts):0] bq_wr_q, bq_w_q, bq_b_q,
  input logic [4*MaxBursts-1:0]     bq_len_flat  // bq_len_q[k] at [4k +: 4]
);

  localparam int QW = $clog2(MaxBursts);
  if (MaxBursts != 4) begin : gen_bind_check
    $error("eslam_axi_write_master_fv: the bind below flattens bq_len_q for MaxBursts 4");
  end
  localparam logic [1:0] StIdle = 2'd0;

  // ------------------------------------------------------------------ reset
  logic f_on, f_past_on;   // after the reset cycle; and a cycle ago
  eslam_fv_reset u_fv_reset (.clk_i, .rst_ni, .on_o(f_on), .past_on_o(f_past_on));

  // ------------------------------------------------------------------ handshakes
  eslam_pkg::axi_aw_chan_t aw;
  logic aw_valid, aw_ready, aw_fire, w_valid, w_ready, w_fire, w_last, b_valid, b_fire;
  assign aw       = axi_req_o.aw;
  assign aw_valid = axi_req_o.aw_valid;
  assign aw_ready = axi_rsp_i.aw_ready;
  assign aw_fire  = aw_valid && aw_ready;
  assign w_valid  = axi_req_o.w_valid;
  assign w_ready  = axi_rsp_i.w_ready;
  assign w_fire   = w_valid && w_ready;
  assign w_last   = axi_req_o.w.last;
  assign b_valid  = axi_rsp_i.b_valid;
  assign b_fire   = b_valid && axi_req_o.b_ready;

  logic start;  // a start the design takes (it ignores start_i while busy)
  assign start = start_i && !busy_o;

  // ------------------------------------------------------------------ reference
  logic [31:0] f_base, f_size;
  logic        f_bad;         // the job is refused: B or S not a multiple of 8, or B + S above 2^32
  logic        f_wrap;        // ... B + S above 2^32 (error_o a cycle after the start)
  logic        f_started;     // the cycle after a start
  logic        f_err, f_done;
  logic        f_aw_stall;    // last cycle: AW offered and not taken
  logic        f_w_stall;
  eslam_pkg::axi_aw_chan_t f_aw_prev;
  eslam_pkg::axi_w_chan_t  f_w_prev;
  // Bursts whose AW was offered and whose WLAST was not yet sent: their AWLEN.
  logic [3:0]  f_lenq [MaxBursts];
  logic [QW:0] f_lq_wr, f_lq_rd;
  logic [3:0]  f_wbeat;       // W beats sent of the burst at f_lq_rd
  logic [QW+1:0] f_aw_out;    // AWs accepted, B not yet received
  logic [QW+1:0] f_wl_out;    // WLAST beats sent, B not yet received

  logic aw_first;             // the first cycle an AW is offered
  assign aw_first = aw_valid && !f_aw_stall;

  logic [QW:0] f_lq_count;
  logic [3:0]  f_head_len;
  assign f_lq_count = f_lq_wr - f_lq_rd;
  assign f_head_len = f_lenq[f_lq_rd[QW-1:0]];

  // done: set when busy falls, cleared by a start.
  logic f_busy_prev, f_done_now;
  always @(posedge clk_i) f_busy_prev <= rst_ni && busy_o;
  assign f_done_now = f_done || (f_busy_prev && !busy_o);

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      f_err      <= 1'b0;
      f_done     <= 1'b0;
      f_aw_stall <= 1'b0;
      f_w_stall  <= 1'b0;
      f_lq_wr    <= '0;
      f_lq_rd    <= '0;
      f_wbeat    <= '0;
      f_aw_out   <= '0;
      f_wl_out   <= '0;
      f_started  <= 1'b0;
    end else begin
      f_started  <= start;
      f_aw_stall <= aw_valid && !aw_ready;
      f_w_stall  <= w_valid && !w_ready;
      if (start) begin
        f_wrap <= 33'(base_i) + 33'(size_i) > 33'h1_0000_0000;
        f_bad  <= (base_i[2:0] != 3'd0) || (size_i[2:0] != 3'd0) ||
                  33'(base_i) + 33'(size_i) > 33'h1_0000_0000;
        f_err  <= (base_i[2:0] != 3'd0) || (size_i[2:0] != 3'd0);
      end
      if (f_started && f_wrap) f_err <= 1'b1;
      f_done <= f_done_now && !start;
      if (busy_o && b_fire && f_aw_out != '0 && axi_rsp_i.b.resp != 2'b00) f_err <= 1'b1;
      if (aw_first) begin
        f_lenq[f_lq_wr[QW-1:0]] <= aw.len[3:0];
        f_lq_wr <= f_lq_wr + 1'b1;
      end
      if (w_fire) begin
        if (w_last) begin
          f_lq_rd <= f_lq_rd + 1'b1;
          f_wbeat <= '0;
        end else begin
          f_wbeat <= f_wbeat + 1'b1;
        end
      end
      f_aw_out <= f_aw_out + (QW+2)'(aw_fire) - (QW+2)'(b_fire);
      f_wl_out <= f_wl_out + (QW+2)'(w_fire && w_last) - (QW+2)'(b_fire);
    end
    f_aw_prev <= aw;
    f_w_prev  <= axi_req_o.w;
    if (rst_ni && start) begin
      f_base <= base_i;
      f_size <= size_i;
    end
  end


  // ------------------------------------------------------------------ environment
  // A B response only for a burst with its AW and its WLAST accepted.
  always @* begin
    if (f_on && b_valid) assume (f_aw_out != '0 && f_wl_out != '0);
  end

  // ------------------------------------------------------------------ guarantees
  logic [32:0] bytes;      // 8 (AWLEN + 1)
  logic [31:0] off32;
  logic [32:0] off;        // AWADDR - B (mod 2^32)
  assign bytes = 33'({aw.len + 8'd1, 3'd0});
  assign off32 = aw.addr - f_base;
  assign off   = {1'b0, off32};

  always @* begin
    if (f_on) begin
      if (aw_valid) begin
        a_aw_in_buffer: assert (off + bytes <= 33'(f_size));
        a_aw_no_wrap: assert (33'(aw.addr) >= 33'(f_base) &&
                              33'(aw.addr) + bytes <= 33'(f_base) + 33'(f_size));
        a_aw_4k: assert (13'(aw.addr[11:0]) + 13'(bytes) <= 13'h1000);
        a_aw_legal: assert (aw.len[7:4] == 4'd0 && aw.size == 3'd3 && aw.burst == 2'b01 &&
                            aw.addr[2:0] == 3'd0 && aw.id == '0);
        a_bad_job_quiet: assert (!f_bad);
      end
      if (w_valid) begin
        a_w_strb: assert (axi_req_o.w.strb == 8'hff);
        a_w_after_aw: assert (f_lq_count != '0);
        a_wlast: assert (w_last == (f_wbeat == f_head_len));
      end
      a_outstanding: assert (f_aw_out <= (QW+2)'(MaxBursts) &&
                             f_aw_out + (QW+2)'(aw_valid) <= (QW+2)'(MaxBursts));
      if (!busy_o) begin
        a_idle_drained: assert (!aw_valid && !w_valid && f_aw_out == '0 && f_wl_out == '0 &&
                                f_lq_count == '0 && f_wbeat == '0);
      end
      a_done: assert (done_o == f_done_now);
      a_error: assert (error_o == f_err);
      a_no_read: assert (!axi_req_o.ar_valid);
      a_b_ready: assert (axi_req_o.b_ready);
    end
  end

  always @* begin
    if (f_on && f_past_on) begin
      if (f_aw_stall) a_aw_stable: assert (aw_valid && aw == f_aw_prev);
      if (f_w_stall)  a_w_stable: assert (w_valid && axi_req_o.w == f_w_prev);
    end
  end

  // ------------------------------------------------------------------ invariants
  logic [3:0] bq_len [MaxBursts];  // the design's burst queue (AWLEN of each)
  for (genvar k = 0; k < MaxBursts; k++) begin : g_len
    assign bq_len[k] = bq_len_flat[4*k +: 4];
  end
  logic [QW-1:0] f_lq_last;  // the reference's last pushed burst
  assign f_lq_last = f_lq_wr[QW-1:0] - 1'b1;
  logic [QW-1:0] bq_last;  // the design's last loaded burst
  assign bq_last = bq_wr_q[QW-1:0] - 1'b1;
  logic [QW:0] d_out, d_wl;  // the design's bursts without B; the reference's with WLAST, without B
  assign d_out = bq_wr_q - bq_b_q;
  assign d_wl  = f_lq_rd - bq_b_q;
  logic [QW:0] d_base;   // the design's first burst with W beats not all sent
  assign d_base = bq_w_q - (QW+1)'(w_valid_q && w_last_q);

  always @* begin
    if (f_on) begin
      a_inv_valid: assert (w_valid == w_valid_q && w_last == w_last_q);
      a_inv_q_rd: assert (d_base == f_lq_rd);
      a_inv_q_wr: assert (f_lq_wr + (QW+1)'(aw_first) == bq_wr_q);
      a_inv_q_count: assert (f_lq_count + (QW+1)'(aw_first) <= (QW+1)'(MaxBursts));
      a_inv_outstanding: assert (f_aw_out + (QW+2)'(aw_valid) == (QW+2)'(d_out));
      a_inv_out_range: assert (f_wl_out <= (QW+2)'(MaxBursts) && d_out <= (QW+1)'(MaxBursts));
      a_inv_wl_out: assert (f_wl_out == (QW+2)'(d_wl));
      a_inv_b_le_w: assert (d_wl <= d_out);
      if (w_valid_q && !w_last_q) a_inv_beat_mid: assert (w_beat_q == f_wbeat + 4'd1);
      if (w_valid_q && w_last_q) a_inv_beat_last: assert (w_beat_q == 4'd0 && f_wbeat == f_head_len);
      if (!w_valid_q) a_inv_beat_idle: assert (w_beat_q == f_wbeat);
      if (f_lq_count != '0) a_inv_beat_le: assert (f_wbeat <= f_head_len);
      else a_inv_beat_zero: assert (f_wbeat == '0 && w_beat_q == '0);
      if (bq_w_q != bq_wr_q) a_inv_dbeat_le: assert (w_beat_q <= bq_len[bq_w_q[QW-1:0]]);
      if (aw_valid && !aw_first) a_inv_aw_tail: assert (f_lenq[f_lq_last] == aw.len[3:0]);
      if (aw_valid) begin
        a_inv_aw_len: assert (bq_len[bq_last] == aw.len[3:0]);
        a_inv_aw_end: assert (aw.addr + bytes[31:0] == addr_q);
      end
      a_inv_state: assert (busy_o == (state_q != StIdle) && state_q != 2'd3);
      if (busy_o) begin
        a_inv_capacity: assert (capacity_q == f_size[31:3]);
        a_inv_end: assert (end_q == 33'(f_base) + 33'(f_size) &&
                           f_wrap == (end_q > 33'h1_0000_0000));
        a_inv_bad_def: assert (f_bad == (f_base[2:0] != 3'd0 || f_size[2:0] != 3'd0 || f_wrap));
        a_inv_accepted: assert (accepted_q <= capacity_q && 29'(uncommitted_q) <= accepted_q);
        a_inv_full: assert (full_q == (accepted_q == capacity_q));
        if (!f_bad) a_inv_addr: assert (addr_q - f_base == {accepted_q - 29'(uncommitted_q), 3'd0});
        a_inv_bad: assert (!f_bad || ((error_o || (started_q && f_wrap)) && f_aw_out == '0 &&
                                      !aw_valid && f_lq_count == '0));
        if (started_q) a_inv_started: assert (state_q == 2'd1 && stale_q && accepted_q == '0 &&
                                              uncommitted_q == '0 && f_aw_out == '0 &&
                                              f_lq_count == '0 && !aw_valid && f_started);
      end
      if (!stale_q) a_inv_to_4k: assert (to_4k_q == eslam_pkg::beats_to_4k(addr_q[11:3]));
      if (!busy_o) a_inv_idle: assert (bq_wr_q == bq_b_q && bq_w_q == bq_wr_q && !w_valid_q);
    end
  end
  // The FIFO holds the uncommitted words and the words of the loaded bursts
  // not yet moved to the W register.
  localparam int CntW = $clog2(FifoDepth) + 1;
  logic [CntW-1:0] fifo_count;
  logic [CntW+1:0] d_loaded_words;   // wide: no wrap
  logic [QW:0]     d_to_load;   // the design's bursts with beats not yet in the W register
  logic [CntW+1:0] d_words [MaxBursts+1];
  assign fifo_count = wr_ptr_q - rd_ptr_q;
  assign d_to_load  = bq_wr_q - bq_w_q;
  assign d_words[0] = '0;
  for (genvar k = 0; k < MaxBursts; k++) begin : g_words
    logic [QW-1:0] rel;
    assign rel = QW'(k) - bq_w_q[QW-1:0];
    assign d_words[k+1] = d_words[k] + (((QW+1)'(rel) < d_to_load) ? (CntW+2)'(bq_len[k]) + 1'b1 : '0);
  end
  assign d_loaded_words = d_words[MaxBursts] - (CntW+2)'(w_beat_q);
  always @* begin
    if (f_on) begin
      a_inv_to_load: assert (d_to_load <= d_out);
      a_inv_fifo_count: assert (fifo_count <= CntW'(FifoDepth));
      a_inv_fifo: assert ((CntW+2)'(fifo_count) == (CntW+2)'(uncommitted_q) + d_loaded_words &&
                          (CntW+2)'(w_beat_q) <= d_words[MaxBursts]);
    end
  end

  // The live entries of the reference queue equal the design's.
  for (genvar k = 0; k < MaxBursts; k++) begin : g_q
    logic [QW-1:0] rel;   // a declared width: Yosys 0.23 sizes QW'(k) - x at 32 bits
    logic live;
    assign rel  = QW'(k) - f_lq_rd[QW-1:0];
    assign live = (QW+1)'(rel) < f_lq_count;
    always @* begin
      if (f_on && live) assert (f_lenq[k] == bq_len[k]);
    end
  end

endmodule

bind eslam_axi_write_master eslam_axi_write_master_fv #(
  .MaxBursts(MaxBursts), .FifoDepth(FifoDepth)
) u_fv (.*, .bq_len_flat({bq_len_q[3], bq_len_q[2], bq_len_q[1], bq_len_q[0]}));
