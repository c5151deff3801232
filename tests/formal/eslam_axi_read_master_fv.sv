// eslam_axi_read_master_fv: the formal properties of eslam_axi_read_master
// (tests/formal/README.md; issue 21). Bound into the design by
// tests/formal/formal.py (Yosys 0.23 does not apply `bind` itself); it sees the
// ports and, for the induction invariants only, the internal state by name.
//
// Environment (assume, inputs only): reset in the first cycle, then none; an R
// beat only for an accepted AR whose RLAST has not come, RLAST exactly on its
// beat ARLEN + 1 (AXI4 A3.4.1). start_i and the region, ARREADY, RRESP, RDATA
// and out_ready_i are free in every cycle.
//
// Guarantees (assert, ports), for every job started while idle with the region
// B, S (stride), W (width), H (height) latched at start_i:
//   a_ar_in_region   every burst lies in a row: AR k is exactly the next piece
//                    of row y < H, [B + y S (mod 2^32), + 8 ceil(W / 8)), in
//                    raster order, and stays inside it: every byte of every
//                    burst is a byte of the region
//   a_ar_no_wrap     ... and below 2^32: B + y S + 8 ceil(W / 8) <= 2^32 for
//                    every burst of row y (no wrap to address 0)
//   a_ar_4k          no burst crosses a 4 KiB boundary
//   a_ar_legal       ARLEN <= 15 (AXI3), ARSIZE 3, ARBURST INCR, ARADDR on a beat, ID 0
//   a_ar_stable      ARVALID held until ARREADY, the payload stable
//   a_outstanding    ARs offered or accepted without their RLAST <= MaxBursts
//   a_r_ready        RREADY always high (R never stalls)
//   a_no_beat_lost   every OKAY beat before an error enters the FIFO, never a full one
//   a_idle_drained   not busy: no AR offered, every burst's R beats back, the
//                    output empty; done_o only then
//   a_done, a_error  done_o and error_o equal their reference: done at the end of
//                    every job (at once for a bad one); error for a misaligned
//                    base or stride, a zero or misfitting width, a zero height,
//                    an RRESP other than OKAY, or the next piece of the region at
//                    or above 2^32, and never otherwise
//   a_range          range_o exactly for the last of these
//   a_bad_job_quiet  a bad job makes no bus traffic
//   a_no_write       AW and W idle
// Internal invariants (a_inv_*): the design's next burst, credits and counters
// against the reference, so that k-induction closes.
module eslam_axi_read_master_fv #(
  parameter int MaxBursts = 4,
  parameter int FifoDepth = 64,
  parameter int CoordW    = 11,
  parameter int OutBytes  = 1
) (
  // The design's ports.
  input logic                clk_i, rst_ni, start_i, busy_o, done_o, error_o, range_o, out_valid_o,
  input logic [31:0]         base_i, stride_i,
  input logic [CoordW-1:0]   width_i, height_i,
  input eslam_pkg::axi_req_t axi_req_o,
  input eslam_pkg::axi_rsp_t axi_rsp_i,
  // Internal state (invariants only).
  input logic                           error_q, stale_q, push,
  input logic [1:0]                     state_q,
  input logic [4:0]                     burst_beats,
  input logic [CoordW-3:0]              beats_left_q,
  input logic [CoordW-1:0]              rows_left_q, width_q,
  input logic [31:0]                    stride_q,
  input logic [32:0]                    addr_q, row_addr_q,
  input logic [$clog2(MaxBursts+1)-1:0] outstanding_q,
  input logic [$clog2(FifoDepth):0]     reserved_q, wr_ptr_q, rd_ptr_q
);

  localparam int BeatW = CoordW - 2;
  localparam int CntW  = $clog2(FifoDepth) + 1;
  localparam int OutW  = $clog2(MaxBursts + 1);
  localparam int QW    = $clog2(MaxBursts);
  localparam logic [1:0] StIdle = 2'd0, StRun = 2'd1, StDrain = 2'd2;

  if ((1 << QW) != MaxBursts) begin : gen_q_check
    $error("eslam_axi_read_master_fv: MaxBursts must be a power of two here");
  end

  // ------------------------------------------------------------------ reset
  logic f_on, f_past_on;   // after the reset cycle; and a cycle ago
  eslam_fv_reset u_fv_reset (.clk_i, .rst_ni, .on_o(f_on), .past_on_o(f_past_on));

  // ------------------------------------------------------------------ handshakes
  eslam_pkg::axi_ar_chan_t ar;
  logic ar_valid, ar_fire, r_valid, r_fire, r_last, r_ok;
  logic [4:0] ar_beats;                 // ARLEN + 1 (1..16 when legal)
  assign ar       = axi_req_o.ar;
  assign ar_valid = axi_req_o.ar_valid;
  assign ar_fire  = ar_valid && axi_rsp_i.ar_ready;
  assign ar_beats = 5'(ar.len[3:0]) + 5'd1;
  assign r_valid  = axi_rsp_i.r_valid;
  assign r_fire   = r_valid && axi_req_o.r_ready;
  assign r_last   = axi_rsp_i.r.last;
  assign r_ok     = axi_rsp_i.r.resp == 2'b00;

  logic start, bad_start;
  assign start     = start_i && !busy_o;
  assign bad_start = (base_i[2:0] != 3'd0) || (stride_i[2:0] != 3'd0) || (width_i == '0) ||
                     (height_i == '0) || ((width_i & CoordW'(OutBytes - 1)) != '0);

  function automatic logic [BeatW-1:0] beats_of(input logic [CoordW-1:0] w);
    logic [CoordW:0] sum;
    sum      = (CoordW+1)'(w) + (CoordW+1)'(7);
    beats_of = BeatW'(sum >> 3);
  endfunction

  // ------------------------------------------------------------------ reference
  // The region, and the next burst of it: row f_row at f_row_addr, f_off beats in.
  logic [31:0]       f_base, f_stride;
  logic [CoordW-1:0] f_width, f_height, f_row;
  logic [BeatW-1:0]  f_rb, f_off;
  logic [31:0]       f_row_addr;
  logic              f_err, f_done, f_range;
  logic              f_ar_stall;
  eslam_pkg::axi_ar_chan_t f_ar_prev;
  // Accepted ARs whose RLAST has not come: their ARLEN; beats of the head received.
  logic [3:0]        f_rq [MaxBursts];
  logic [QW:0]       f_rq_wr, f_rq_rd, f_rq_count;
  logic [3:0]        f_rbeat, f_rq_head;
  localparam int WideW = 33 + CoordW;
  localparam logic [WideW-1:0] Top = WideW'(1) << 32;   // 2^32
  logic [WideW-1:0]  f_row_wide;        // B + y S without the wrap

  assign f_rq_count = f_rq_wr - f_rq_rd;
  assign f_rq_head  = f_rq[f_rq_rd[QW-1:0]];

  // The reference after the burst ar (a_ar_in_region holds it to the next piece).
  logic [CoordW-1:0] n_row;
  logic [BeatW-1:0]  n_off, off_sum;
  logic [31:0]       n_row_addr;
  logic [WideW-1:0]  n_row_wide;
  assign off_sum = f_off + BeatW'(ar_beats);
  always @* begin
    n_row      = f_row;
    n_off      = off_sum;
    n_row_addr = f_row_addr;
    n_row_wide = f_row_wide;
    if (off_sum == f_rb) begin
      n_row      = f_row + 1'b1;
      n_off      = '0;
      n_row_addr = f_row_addr + f_stride;
      n_row_wide = f_row_wide + WideW'(f_stride);
    end
  end

  // The design's next burst is the reference's, one burst on while an AR is
  // offered; the job stops (error, range) when it would start at or above 2^32.
  logic [CoordW-1:0] d_row;
  logic [BeatW-1:0]  d_off;
  logic [31:0]       d_row_addr;
  logic [WideW-1:0]  d_row_wide, d_next_wide;
  logic              f_past;
  assign d_row       = ar_valid ? n_row : f_row;
  assign d_off       = ar_valid ? n_off : f_off;
  assign d_row_addr  = ar_valid ? n_row_addr : f_row_addr;
  assign d_row_wide  = ar_valid ? n_row_wide : f_row_wide;
  assign d_next_wide = d_row_wide + WideW'({d_off, 3'd0});
  assign f_past      = busy_o && !f_err && d_row < f_height && d_next_wide >= Top;

  logic f_busy_prev, f_done_now;
  assign f_done_now = f_done || (f_busy_prev && !busy_o);

  always @(posedge clk_i) begin
    f_busy_prev <= rst_ni && busy_o;
    f_ar_prev   <= ar;
    if (!rst_ni) begin
      f_err      <= 1'b0;
      f_range    <= 1'b0;
      f_done     <= 1'b0;
      f_ar_stall <= 1'b0;
      f_rq_wr    <= '0;
      f_rq_rd    <= '0;
      f_rbeat    <= '0;
    end else begin
      f_ar_stall <= ar_valid && !axi_rsp_i.ar_ready;
      f_done     <= start ? bad_start : f_done_now;
      if (start) begin
        f_err      <= bad_start;
        f_range    <= 1'b0;
        f_base     <= base_i;
        f_stride   <= stride_i;
        f_width    <= width_i;
        f_height   <= height_i;
        f_rb       <= beats_of(width_i);
        f_row      <= '0;
        f_off      <= '0;
        f_row_addr <= base_i;
        f_row_wide <= WideW'(base_i);
      end
      if (r_fire && f_rq_count != '0 && !r_ok) f_err <= 1'b1;
      if (f_past) begin
        f_err   <= 1'b1;
        f_range <= 1'b1;
      end
      if (ar_fire) begin
        f_rq[f_rq_wr[QW-1:0]] <= ar.len[3:0];
        f_rq_wr    <= f_rq_wr + 1'b1;
        f_row      <= n_row;
        f_off      <= n_off;
        f_row_addr <= n_row_addr;
        f_row_wide <= n_row_wide;
      end
      if (r_fire && f_rq_count != '0) begin
        if (r_last) begin
          f_rq_rd <= f_rq_rd + 1'b1;
          f_rbeat <= '0;
        end else begin
          f_rbeat <= f_rbeat + 1'b1;
        end
      end
    end
  end

  // ------------------------------------------------------------------ environment
  always @* begin
    if (f_on && r_valid) begin
      assume (f_rq_count != '0);
      assume (r_last == (f_rbeat == f_rq_head));
    end
  end

  // ------------------------------------------------------------------ guarantees
  always @* begin
    if (f_on) begin
      if (ar_valid) begin
        a_ar_in_region: assert (ar.addr == f_row_addr + 32'({f_off, 3'd0}) &&
                                f_row < f_height && BeatW'(ar_beats) <= f_rb - f_off &&
                                ar.len[7:4] == 4'd0);
        a_ar_no_wrap: assert (f_row_wide + WideW'({f_off, 3'd0}) + WideW'({ar_beats, 3'd0}) <= Top);
        a_ar_4k: assert (13'(ar.addr[11:0]) + 13'({ar_beats, 3'd0}) <= 13'h1000);
        a_ar_legal: assert (ar.len[7:4] == 4'd0 && ar.size == 3'd3 && ar.burst == 2'b01 &&
                            ar.addr[2:0] == 3'd0 && ar.id == '0);
        a_bad_job_quiet: assert (busy_o);
      end
      a_outstanding: assert ((QW+2)'(f_rq_count) + (QW+2)'(ar_valid) <= (QW+2)'(MaxBursts));
      a_r_ready: assert (axi_req_o.r_ready);
      if (r_fire && r_ok && !error_o) begin
        a_no_beat_lost: assert (push && (wr_ptr_q - rd_ptr_q) != CntW'(FifoDepth));
      end
      if (!busy_o) begin
        a_idle_drained: assert (!ar_valid && f_rq_count == '0 && f_rbeat == '0 && !out_valid_o);
      end
      a_done: assert (done_o == f_done_now);
      a_error: assert (error_o == f_err);
      a_range: assert (range_o == f_range);
      a_no_write: assert (!axi_req_o.aw_valid && !axi_req_o.w_valid);
    end
  end

  always @* begin
    if (f_on && f_past_on && f_ar_stall) a_ar_stable: assert (ar_valid && ar == f_ar_prev);
  end

  // ------------------------------------------------------------------ invariants

  // Beats promised to the issued bursts and not yet received.
  logic [CntW+1:0] f_inflight [MaxBursts+1];
  assign f_inflight[0] = (CntW+2)'(ar_valid ? ar_beats : 5'd0) - (CntW+2)'(f_rbeat);
  for (genvar k = 0; k < MaxBursts; k++) begin : g_inflight
    logic [QW-1:0] rel;
    assign rel = QW'(k) - f_rq_rd[QW-1:0];
    assign f_inflight[k+1] = f_inflight[k] +
        (((QW+1)'(rel) < f_rq_count) ? (CntW+2)'(f_rq[k]) + 1'b1 : '0);
  end
  logic [CntW-1:0] fifo_count;
  assign fifo_count = wr_ptr_q - rd_ptr_q;

  logic [4:0] to_4k;
  assign to_4k = eslam_pkg::beats_to_4k(addr_q[11:3]);

  always @* begin
    if (f_on) begin
      a_inv_state: assert (state_q != 2'd3 && busy_o == (state_q != StIdle));
      a_inv_outstanding: assert (outstanding_q == OutW'(f_rq_count) + OutW'(ar_valid));
      a_inv_rq: assert (f_rq_count <= (QW+1)'(MaxBursts));
      if (f_rq_count != '0) a_inv_rbeat: assert (f_rbeat <= f_rq_head);
      else a_inv_rbeat0: assert (f_rbeat == '0);
      a_inv_reserved: assert ((CntW+2)'(fifo_count) + f_inflight[MaxBursts] <= (CntW+2)'(reserved_q) &&
                              reserved_q <= CntW'(FifoDepth));
      if (!error_q) a_inv_reserved_eq: assert ((CntW+2)'(fifo_count) + f_inflight[MaxBursts] ==
                                                (CntW+2)'(reserved_q));
      a_inv_error: assert (error_q == error_o);
      if (busy_o) begin
        a_inv_setup: assert (stride_q == f_stride && width_q == f_width &&
                             f_rb == beats_of(f_width) && f_rb != '0 && f_height != '0 &&
                             f_base[2:0] == 3'd0 && f_stride[2:0] == 3'd0 &&
                             (f_width & CoordW'(OutBytes - 1)) == '0);
        a_inv_pos: assert (f_row <= f_height && f_off < f_rb && (f_row < f_height || f_off == '0) &&
                           f_row_addr[2:0] == 3'd0);
        a_inv_wide: assert (f_row_wide[31:0] == f_row_addr && f_row_wide < (Top << 1) &&
                            (!f_range || f_err));
      end
      if (state_q == StRun) begin
        a_inv_next: assert (d_row < f_height && addr_q[31:0] == d_row_addr + 32'({d_off, 3'd0}) &&
                            row_addr_q[31:0] == d_row_addr && beats_left_q == f_rb - d_off &&
                            rows_left_q == f_height - d_row);
        a_inv_next_wide: assert (addr_q == 33'(d_next_wide) && row_addr_q == 33'(d_row_wide) &&
                                 d_row_wide < (Top << 1) && (d_off == '0 || d_next_wide <= Top));
        if (!stale_q) a_inv_len: assert (32'(burst_beats) ==
            ((32'(beats_left_q) < 32'(to_4k)) ? 32'(beats_left_q) : 32'(to_4k)));
      end
      if (state_q == StDrain) a_inv_drain: assert (error_q || d_row == f_height);
      if (state_q == StIdle) a_inv_idle: assert (fifo_count == '0 && outstanding_q == '0);
      if (!busy_o) a_inv_idle_q: assert (f_rq_count == '0);
    end
  end

endmodule

bind eslam_axi_read_master eslam_axi_read_master_fv #(
  .MaxBursts(MaxBursts), .FifoDepth(FifoDepth), .CoordW(CoordW), .OutBytes(OutBytes)
) u_fv (.*);
