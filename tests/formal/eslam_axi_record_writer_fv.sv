// eslam_axi_record_writer_fv: the formal properties of eslam_axi_record_writer
// (tests/formal/README.md). Bound into the design (the bind below, applied by
// tests/formal/formal.py), so it sees the ports and, for the induction
// invariants only, the internal state by name.
//
// Environment (assume, on the inputs only): reset in the first cycle, then
// none; start_i only while the writer is idle (the extractor starts it once a
// run, after the last run's writes: a_start_idle of the design), with base_i
// and size_i multiples of 8 and base_i + size_i at most 2^32 (the extractor's
// setup checks); no record before the first start_i (the extractor starts
// the heap in the same cycle); a B response only for a burst whose AW and WLAST beat were
// both accepted. The records, their slots, abort_i, AWREADY, WREADY, BRESP
// and BID are free in every cycle.
//
// Guarantees (assert, on the ports), with the buffer [B, B + S) latched at the
// last start_i:
//   a_aw_in_buffer  every byte of every burst is in [B, B + S)
//   a_aw_4k         no burst crosses a 4 KiB boundary
//   a_aw_legal      AWLEN <= 5 (a record is 6 beats), AWSIZE 3, INCR, AWADDR on
//                   a beat, ID 0; WSTRB all ones
//   a_aw_stable, a_w_stable   VALID held until READY, the payload stable
//   a_w_after_aw    a W beat only for a burst whose AW was offered
//   a_wlast         WLAST exactly on beat AWLEN + 1 of its burst
//   a_outstanding   AWs offered or accepted without B <= MaxBursts
//   a_idle_drained  not busy: no AW or W offered, every burst's W beats sent
//                   and its B back
//   a_no_read, a_b_ready   AR idle, BREADY high
// Internal invariants (a_inv_*): the relations between stage A, stage B, the
// W register, the AW register, the counters and the reference queue (which
// bursts it holds, in which order, with which AWLEN and how many beats of its
// head were sent) that make the properties inductive (4-induction).
module eslam_axi_record_writer_fv #(
  parameter int SlotW     = 10,
  parameter int FifoDepth = 16,
  parameter int MaxBursts = 16
) (
  // The design's ports.
  input logic                clk_i, rst_ni, start_i, busy_o, in_valid_i,
  input logic [31:0]         base_i, size_i,
  input eslam_pkg::axi_req_t axi_req_o,
  input eslam_pkg::axi_rsp_t axi_rsp_i,
  // Internal state (invariants only).
  input logic                      a_valid_q, a_new_q, a_fits_q, a_split_q, a_second_q,
  input logic                      a_issued_q, b_valid_q, w_valid_q, w_last_q, b_split_q,
  input logic [2:0]                a_first_q, b_first_q, beat_q,
  input logic [31:0]               a_addr_q, base_q,
  input logic [32:0]               size_q,
  input logic [$clog2(MaxBursts):0] outstanding_q
);

  localparam int QW = $clog2(MaxBursts);

  // ------------------------------------------------------------------ reset
  logic f_on, f_past_on;
  eslam_fv_reset u_fv_reset (.clk_i, .rst_ni, .on_o(f_on), .past_on_o(f_past_on));

  // ------------------------------------------------------------------ handshakes
  eslam_pkg::axi_aw_chan_t aw;
  logic aw_valid, aw_fire, w_valid, w_fire, w_last, b_valid, b_fire;
  assign aw       = axi_req_o.aw;
  assign aw_valid = axi_req_o.aw_valid;
  assign aw_fire  = aw_valid && axi_rsp_i.aw_ready;
  assign w_valid  = axi_req_o.w_valid;
  assign w_fire   = w_valid && axi_rsp_i.w_ready;
  assign w_last   = axi_req_o.w.last;
  assign b_valid  = axi_rsp_i.b_valid;
  assign b_fire   = b_valid && axi_req_o.b_ready;

  // ------------------------------------------------------------------ reference
  logic [31:0] f_base;
  logic [32:0] f_size;
  logic        f_started;    // a start_i since reset
  logic        f_aw_stall, f_w_stall;
  eslam_pkg::axi_aw_chan_t f_aw_prev;
  eslam_pkg::axi_w_chan_t  f_w_prev;
  // Bursts whose AW was offered and whose WLAST was not yet sent: their AWLEN.
  logic [2:0]    f_lenq [MaxBursts];
  logic [QW:0]   f_lq_wr, f_lq_rd;
  logic [2:0]    f_wbeat;      // W beats sent of the burst at f_lq_rd
  logic [QW+1:0] f_aw_out;     // AWs accepted, B not yet received
  logic [QW+1:0] f_wl_out;     // WLAST beats sent, B not yet received

  logic aw_first;              // the first cycle an AW is offered
  assign aw_first = aw_valid && !f_aw_stall;

  logic [QW:0] f_lq_count;
  logic [2:0]  f_head_len;
  assign f_lq_count = f_lq_wr - f_lq_rd;
  assign f_head_len = f_lenq[f_lq_rd[QW-1:0]];

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      f_aw_stall <= 1'b0;
      f_w_stall  <= 1'b0;
      f_lq_wr    <= '0;
      f_lq_rd    <= '0;
      f_wbeat    <= '0;
      f_aw_out   <= '0;
      f_wl_out   <= '0;
      f_started  <= 1'b0;
    end else begin
      if (start_i) f_started <= 1'b1;
      f_aw_stall <= aw_valid && !axi_rsp_i.aw_ready;
      f_w_stall  <= w_valid && !axi_rsp_i.w_ready;
      if (aw_first) begin
        f_lenq[f_lq_wr[QW-1:0]] <= aw.len[2:0];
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
    if (start_i) begin
      f_base <= base_i;
      f_size <= 33'(size_i);
    end
  end

  // ------------------------------------------------------------------ environment
  always @* begin
    if (f_on) begin
      if (b_valid) assume (f_aw_out != '0 && f_wl_out != '0);
      if (!f_started && !start_i) assume (!in_valid_i);
      if (start_i) begin
        assume (!busy_o);
        assume (base_i[2:0] == 3'd0 && size_i[2:0] == 3'd0);
        assume (33'(base_i) + 33'(size_i) <= 33'h1_0000_0000);
      end
    end
  end

  // ------------------------------------------------------------------ guarantees
  logic [32:0] bytes;      // 8 (AWLEN + 1)
  assign bytes = 33'({aw.len + 8'd1, 3'd0});

  always @* begin
    if (f_on) begin
      if (aw_valid) begin
        a_aw_in_buffer: assert (33'(aw.addr) >= 33'(f_base) &&
                                33'(aw.addr) + bytes <= 33'(f_base) + f_size);
        a_aw_4k: assert (13'(aw.addr[11:0]) + 13'(bytes) <= 13'h1000);
        a_aw_legal: assert (aw.len <= 8'd5 && aw.size == 3'd3 && aw.burst == 2'b01 &&
                            aw.addr[2:0] == 3'd0 && aw.id == '0);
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
  // B's bursts: the first (b_first_q beats) and, split, the second; the beat
  // beat_q of the record is the next to load into the W register.
  logic [2:0] b_len0, b_len1;   // AWLEN of B's first / second burst
  assign b_len0 = b_split_q ? b_first_q - 3'd1 : 3'd5;
  assign b_len1 = 3'd5 - b_first_q;
  // A's bursts loaded so far, and their lengths.
  logic [1:0] a_loaded;
  assign a_loaded = !a_valid_q || a_new_q || !a_fits_q ? 2'd0 :
                    a_issued_q ? (a_split_q ? 2'd2 : 2'd1) : (a_second_q ? 2'd1 : 2'd0);

  always @* begin
    if (f_on) begin
      if (f_started) begin
        a_inv_base: assert (base_q == f_base && size_q == f_size &&
                            33'(f_base) + f_size <= 33'h1_0000_0000 && f_base[2:0] == 3'd0);
      end else begin
        a_inv_unstarted: assert (!busy_o);
      end
      a_inv_w_valid: assert (w_valid == w_valid_q && w_last == w_last_q);
      a_inv_outstanding: assert ((QW+2)'(outstanding_q) == f_aw_out + (QW+2)'(aw_valid));
      a_inv_out_range: assert (outstanding_q <= (QW+1)'(MaxBursts) &&
                               f_wl_out <= f_aw_out);
      a_inv_first: assert (!a_valid_q || a_new_q || !a_fits_q ||
                           (a_first_q >= 3'd1 && a_first_q <= 3'd6 &&
                            a_split_q == (a_first_q != 3'd6)));
      a_inv_b_first: assert (!b_valid_q ||
                             (b_first_q >= 3'd1 && b_first_q <= 3'd6 &&
                              b_split_q == (b_first_q != 3'd6)));
      if (a_valid_q && !a_new_q && a_second_q) begin
        a_inv_a_second: assert (a_fits_q && (a_issued_q || a_split_q));
      end
      if (a_valid_q && a_issued_q) begin
        a_inv_a_issued: assert (!a_new_q && a_fits_q && a_second_q);
      end
      if (a_valid_q && !a_new_q && a_fits_q) begin
        a_inv_a_addr: assert (33'(a_addr_q) >= 33'(f_base) &&
                              33'(a_addr_q) + 33'd48 <= 33'(f_base) + f_size &&
                              a_addr_q[2:0] == 3'd0);
      end
      if (a_valid_q && a_new_q) begin
        a_inv_a_new: assert (!a_second_q && !a_issued_q);
      end
      if (!busy_o) a_inv_idle: assert (!a_valid_q && !b_valid_q && !w_valid_q && outstanding_q == '0);
    end
  end

  // The reference queue (bursts offered, WLAST not sent), oldest first: the
  // last burst of the record before B's while its last beat waits in the W
  // register (old), B's bursts not finished, then A's bursts offered.
  logic       old;            // the W register holds the last beat of the record before B's
  logic [2:0] sent;           // beats of B's record accepted
  logic [1:0] b_n, a_n;       // B's / A's bursts in the queue
  logic [2:0] b_head_len, b_head_beat;
  logic [QW-1:0] i_b, i_a;    // queue positions of B's first and A's first entry
  assign old  = w_valid_q && (!b_valid_q || beat_q == 3'd0);
  assign sent = beat_q - 3'((w_valid_q && !old) ? 1 : 0);
  assign b_n  = !b_valid_q ? 2'd0 : (b_split_q && sent < b_first_q) ? 2'd2 : 2'd1;
  assign b_head_len  = (b_split_q && sent >= b_first_q) ? 3'd5 - b_first_q : b_len0;
  assign b_head_beat = (b_split_q && sent >= b_first_q) ? sent - b_first_q : sent;
  assign a_n  = a_loaded - 2'((aw_valid && aw_first) ? 1 : 0);
  assign i_b  = f_lq_rd[QW-1:0] + QW'(old);
  assign i_a  = i_b + QW'(b_n);
  logic [4:0] f_to_4k;
  assign f_to_4k = eslam_pkg::beats_to_4k(a_addr_q[11:3]);

  always @* begin
    if (f_on) begin
      a_inv_q_count: assert (f_lq_count == (QW+1)'(old) + (QW+1)'(b_n) + (QW+1)'(a_n));
      a_inv_q_out: assert ((QW+2)'(f_lq_count) ==
                           f_aw_out - f_wl_out + (QW+2)'(aw_valid && !aw_first));
      if (old) a_inv_old: assert (w_last_q && f_wbeat == f_head_len);
      if (b_valid_q) begin
        a_inv_b_sent: assert (beat_q <= 3'd5 && (old || !w_valid_q || beat_q != 3'd0));
        a_inv_b_len: assert (f_lenq[i_b] == b_head_len);
        if (b_n == 2'd2) a_inv_b_len1: assert (f_lenq[i_b + QW'(1)] == b_len1);
        if (!old) a_inv_b_beat: assert (f_wbeat == b_head_beat);
        else a_inv_b_fresh: assert (beat_q == 3'd0);
        if (w_valid_q && !old) begin
          a_inv_w_last: assert (w_last_q == (b_split_q && beat_q == b_first_q));
        end
      end else if (!old) begin
        a_inv_no_b: assert (f_wbeat == '0);
      end
      if (a_n >= 2'd1) a_inv_a_len0: assert (f_lenq[i_a] == (a_split_q ? a_first_q - 3'd1 : 3'd5));
      if (a_n == 2'd2) a_inv_a_len1: assert (f_lenq[i_a + QW'(1)] == 3'd5 - a_first_q);
      if (aw_valid) begin
        a_inv_aw_a: assert (a_valid_q && !a_new_q && a_fits_q && a_second_q);
        if (a_issued_q && a_split_q) begin
          a_inv_aw_second: assert (aw.addr == a_addr_q + {26'd0, a_first_q, 3'd0} &&
                                   aw.len[2:0] == 3'd5 - a_first_q);
        end else begin
          a_inv_aw_first: assert (aw.addr == a_addr_q &&
                                  aw.len[2:0] == (a_split_q ? a_first_q - 3'd1 : 3'd5));
        end
        if (!aw_first) a_inv_aw_tail: assert (f_lenq[f_lq_wr[QW-1:0] - QW'(1)] == aw.len[2:0]);
      end
      if (a_valid_q && !a_new_q && a_fits_q) begin
        a_inv_a_first: assert (a_first_q == ((f_to_4k < 5'd6) ? f_to_4k[2:0] : 3'd6));
      end
    end
  end

endmodule

bind eslam_axi_record_writer eslam_axi_record_writer_fv #(
  .SlotW(SlotW), .FifoDepth(FifoDepth), .MaxBursts(MaxBursts)
) u_fv (.*);
