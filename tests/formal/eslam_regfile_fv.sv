// eslam_regfile_fv: the formal properties of eslam_regfile (tests/formal/README.md;
// issue 21), bound into the design by tests/formal/formal.py. The map and the
// access types are those of the design's header (eslam_pkg REG_* offsets).
//
// Environment (assume, inputs only): reset in the first cycle, then none; the
// AXI4-Lite master keeps AWVALID / WVALID / ARVALID and their payloads until
// READY (AXI4 A3.2.1). BREADY, RREADY and every core-side input (busy_i, the
// done pulses, the error flags, the counts) are free in every cycle.
//
// Guarantees (assert):
//   a_one_write, a_one_read  at most one write and one read outstanding; BVALID
//                    only for an AW and a W taken, RVALID only for an AR taken:
//                    one response per request, none unasked
//   a_b_latency, a_r_latency  the response comes (B one cycle after both halves
//                    are held, R the cycle after AR)
//   a_b_stable, a_r_stable    BVALID / RVALID held until READY, payload stable
//   a_bresp, a_rresp SLVERR exactly for an unmapped or misaligned address (RDATA 0)
//   a_rdata          a read returns the register's value (the map's view)
//   a_ro_write       a write to a read-only, write-only-without-a-1, unmapped or
//                    misaligned address changes no register (only core events do)
//   a_rw_only_own    a configuration register changes only by a write to it
//   a_w1c            IRQ_STATUS: a written 1 clears its bit (a set in the same
//                    cycle wins), a written 0 keeps it
//   a_start_busy     START (CTRL or MATCH_CTRL) while the engine is busy, or in
//                    the cycle of its start pulse, is refused: no pulse, nothing
//                    cleared, START_WHILE_BUSY set (sw/driver/accelerator.cpp)
//   a_start_ok       START while idle pulses start_o once and clears DONE and
//                    ERROR_FLAGS (events of the same cycle kept)
//   a_start_cause    start_o / match_start_o only after such a START write
module eslam_regfile_fv (
  input logic                     clk_i, rst_ni,
  input eslam_pkg::axi_lite_req_t axi_lite_req_i,
  input eslam_pkg::axi_lite_rsp_t axi_lite_rsp_o,
  // Outputs: the programmed job.
  input logic        start_o, match_start_o, match_follow_o,
  input logic [7:0]  fast_threshold_o, fast_threshold_low_o,
  input logic [11:0] image_width_o, image_height_o, max_features_o, query_count_o,
  input logic [15:0] image_stride_o, map_stride_o, query_stride_o,
  input logic [23:0] map_count_o,
  input logic [31:0] image_base_o, scratch_base_o, scratch_size_o, result_base_o, result_size_o,
  input logic [31:0] map_base_o, query_base_o, match_result_base_o, match_result_size_o,
  input logic [31:0] match_window_o,
  input logic [eslam_pkg::REG_MATCH_GUIDE_BITS-1:0] match_guide_o,
  // Inputs: the engines' status.
  input logic        busy_i, done_pulse_i, match_busy_i, match_done_pulse_i,
  input logic [11:0] feature_count_i, match_count_i,
  input logic [31:0] cycles_i, match_cycles_i,
  input logic [eslam_pkg::REG_ERROR_FLAGS_BITS-1:0]       error_flags_i,
  input logic [eslam_pkg::REG_MATCH_ERROR_FLAGS_BITS-1:0] match_error_flags_i,
  // Internal state.
  input logic        aw_have_q, w_have_q, bvalid_q, rvalid_q, wr_en,
  input logic        start_q, mstart_q, done_q, mdone_q, qsrc_mem_q,
  input logic [3:0]  w_strb_q, irq_enable_q, irq_status_q,
  input logic [11:0] aw_addr_q,
  input logic [31:0] w_data_q,
  input logic [eslam_pkg::REG_ERROR_FLAGS_BITS-1:0]       error_q,
  input logic [eslam_pkg::REG_MATCH_ERROR_FLAGS_BITS-1:0] merror_q
);

  // ------------------------------------------------------------------ the map (header)
  function automatic logic is_ro(input logic [11:0] a);
    is_ro = a == eslam_pkg::REG_ID || a == eslam_pkg::REG_VERSION || a == eslam_pkg::REG_STATUS ||
            a == eslam_pkg::REG_ERROR_FLAGS || a == eslam_pkg::REG_FEATURE_COUNT ||
            a == eslam_pkg::REG_CYCLES || a == eslam_pkg::REG_MATCH_STATUS ||
            a == eslam_pkg::REG_MATCH_ERROR_FLAGS || a == eslam_pkg::REG_MATCH_COUNT ||
            a == eslam_pkg::REG_MATCH_CYCLES;
  endfunction
  function automatic logic is_cfg(input logic [11:0] a);   // RW, configuration
    is_cfg = a == eslam_pkg::REG_IMAGE_BASE || a == eslam_pkg::REG_IMAGE_STRIDE ||
             a == eslam_pkg::REG_IMAGE_WIDTH || a == eslam_pkg::REG_IMAGE_HEIGHT ||
             a == eslam_pkg::REG_SCRATCH_BASE || a == eslam_pkg::REG_SCRATCH_SIZE ||
             a == eslam_pkg::REG_RESULT_BASE || a == eslam_pkg::REG_RESULT_SIZE ||
             a == eslam_pkg::REG_FAST_THRESHOLD || a == eslam_pkg::REG_MAX_FEATURES ||
             a == eslam_pkg::REG_QUERY_SOURCE || a == eslam_pkg::REG_MAP_BASE ||
             a == eslam_pkg::REG_MAP_STRIDE || a == eslam_pkg::REG_MAP_COUNT ||
             a == eslam_pkg::REG_QUERY_BASE || a == eslam_pkg::REG_QUERY_STRIDE ||
             a == eslam_pkg::REG_QUERY_COUNT || a == eslam_pkg::REG_MATCH_RESULT_BASE ||
             a == eslam_pkg::REG_MATCH_RESULT_SIZE || a == eslam_pkg::REG_MATCH_GUIDE ||
             a == eslam_pkg::REG_MATCH_WINDOW;
  endfunction
  function automatic logic is_mapped(input logic [11:0] a);
    is_mapped = is_ro(a) || is_cfg(a) || a == eslam_pkg::REG_CTRL || a == eslam_pkg::REG_MATCH_CTRL ||
                a == eslam_pkg::REG_IRQ_ENABLE || a == eslam_pkg::REG_IRQ_STATUS;
  endfunction
  function automatic logic is_ok(input logic [11:0] a);   // answers OKAY
    is_ok = a[1:0] == 2'b00 && is_mapped(a);
  endfunction

  // ------------------------------------------------------------------ reset
  logic f_on, f_past_on;   // after the reset cycle; and a cycle ago
  eslam_fv_reset u_fv_reset (.clk_i, .rst_ni, .on_o(f_on), .past_on_o(f_past_on));

  // ------------------------------------------------------------------ handshakes
  logic aw_hs, w_hs, b_hs, ar_hs, r_hs;
  assign aw_hs = axi_lite_req_i.aw_valid && axi_lite_rsp_o.aw_ready;
  assign w_hs  = axi_lite_req_i.w_valid && axi_lite_rsp_o.w_ready;
  assign b_hs  = axi_lite_rsp_o.b_valid && axi_lite_req_i.b_ready;
  assign ar_hs = axi_lite_req_i.ar_valid && axi_lite_rsp_o.ar_ready;
  assign r_hs  = axi_lite_rsp_o.r_valid && axi_lite_req_i.r_ready;

  // ------------------------------------------------------------------ reference
  logic [1:0]  f_aw_out, f_w_out, f_ar_out;   // requests taken, response not yet taken
  logic [11:0] f_aw_addr, f_ar_addr;
  logic [31:0] f_rd_value;                   // the value the register had at the AR
  logic        f_b_wait;                     // both halves held last cycle, no B
  logic        f_aw_stall, f_w_stall, f_ar_stall, f_b_stall, f_r_stall;
  eslam_pkg::axi_lite_req_t f_req_prev;
  eslam_pkg::axi_lite_rsp_t f_rsp_prev;

  // The register at address a as the map shows it.
  logic [31:0] status_v, mstatus_v;
  always @* begin
    status_v  = {29'd0, error_q != '0, done_q, busy_i};
    mstatus_v = {29'd0, merror_q != '0, mdone_q, match_busy_i};
  end
  function automatic logic [31:0] view(input logic [11:0] a, input logic [31:0] st,
                                       input logic [31:0] mst);
    unique case (a)
      eslam_pkg::REG_ID:                view = 32'h45534c4d;
      eslam_pkg::REG_VERSION:           view = eslam_pkg::REG_VERSION_RESET;
      eslam_pkg::REG_STATUS:            view = st;
      eslam_pkg::REG_IRQ_ENABLE:        view = 32'(irq_enable_q);
      eslam_pkg::REG_IRQ_STATUS:        view = 32'(irq_status_q);
      eslam_pkg::REG_ERROR_FLAGS:       view = 32'(error_q);
      eslam_pkg::REG_IMAGE_BASE:        view = image_base_o;
      eslam_pkg::REG_IMAGE_STRIDE:      view = 32'(image_stride_o);
      eslam_pkg::REG_IMAGE_WIDTH:       view = 32'(image_width_o);
      eslam_pkg::REG_IMAGE_HEIGHT:      view = 32'(image_height_o);
      eslam_pkg::REG_SCRATCH_BASE:      view = scratch_base_o;
      eslam_pkg::REG_SCRATCH_SIZE:      view = scratch_size_o;
      eslam_pkg::REG_RESULT_BASE:       view = result_base_o;
      eslam_pkg::REG_RESULT_SIZE:       view = result_size_o;
      eslam_pkg::REG_FAST_THRESHOLD:    view = {16'd0, fast_threshold_low_o, fast_threshold_o};
      eslam_pkg::REG_MAX_FEATURES:      view = 32'(max_features_o);
      eslam_pkg::REG_FEATURE_COUNT:     view = 32'(feature_count_i);
      eslam_pkg::REG_CYCLES:            view = cycles_i;
      eslam_pkg::REG_MATCH_STATUS:      view = mst;
      eslam_pkg::REG_MATCH_ERROR_FLAGS: view = 32'(merror_q);
      eslam_pkg::REG_QUERY_SOURCE:      view = 32'(qsrc_mem_q);
      eslam_pkg::REG_MAP_BASE:          view = map_base_o;
      eslam_pkg::REG_MAP_STRIDE:        view = 32'(map_stride_o);
      eslam_pkg::REG_MAP_COUNT:         view = 32'(map_count_o);
      eslam_pkg::REG_QUERY_BASE:        view = query_base_o;
      eslam_pkg::REG_QUERY_STRIDE:      view = 32'(query_stride_o);
      eslam_pkg::REG_QUERY_COUNT:       view = 32'(query_count_o);
      eslam_pkg::REG_MATCH_RESULT_BASE: view = match_result_base_o;
      eslam_pkg::REG_MATCH_RESULT_SIZE: view = match_result_size_o;
      eslam_pkg::REG_MATCH_COUNT:       view = 32'(match_count_i);
      eslam_pkg::REG_MATCH_CYCLES:      view = match_cycles_i;
      eslam_pkg::REG_MATCH_GUIDE:       view = 32'(match_guide_o);
      eslam_pkg::REG_MATCH_WINDOW:      view = match_window_o;
      default:                          view = 32'd0;   // CTRL, MATCH_CTRL (WO), unmapped
    endcase
  endfunction

  always @(posedge clk_i) begin
    f_req_prev <= axi_lite_req_i;
    f_rsp_prev <= axi_lite_rsp_o;
    if (!rst_ni) begin
      f_aw_out   <= '0;
      f_w_out    <= '0;
      f_ar_out   <= '0;
      f_b_wait   <= 1'b0;
      f_aw_stall <= 1'b0;
      f_w_stall  <= 1'b0;
      f_ar_stall <= 1'b0;
      f_b_stall  <= 1'b0;
      f_r_stall  <= 1'b0;
    end else begin
      f_aw_out <= f_aw_out + 2'(aw_hs) - 2'(b_hs);
      f_w_out  <= f_w_out + 2'(w_hs) - 2'(b_hs);
      f_ar_out <= f_ar_out + 2'(ar_hs) - 2'(r_hs);
      f_b_wait <= f_aw_out != '0 && f_w_out != '0 && !axi_lite_rsp_o.b_valid;
      f_aw_stall <= axi_lite_req_i.aw_valid && !axi_lite_rsp_o.aw_ready;
      f_w_stall  <= axi_lite_req_i.w_valid && !axi_lite_rsp_o.w_ready;
      f_ar_stall <= axi_lite_req_i.ar_valid && !axi_lite_rsp_o.ar_ready;
      f_b_stall  <= axi_lite_rsp_o.b_valid && !axi_lite_req_i.b_ready;
      f_r_stall  <= axi_lite_rsp_o.r_valid && !axi_lite_req_i.r_ready;
    end
    if (aw_hs) f_aw_addr <= axi_lite_req_i.aw.addr;
    if (ar_hs) begin
      f_ar_addr  <= axi_lite_req_i.ar.addr;
      f_rd_value <= view(axi_lite_req_i.ar.addr, status_v, mstatus_v);
    end
  end

  // ------------------------------------------------------------------ environment
  always @* begin
    if (f_on && f_past_on) begin
      if (f_aw_stall) assume (axi_lite_req_i.aw_valid && axi_lite_req_i.aw == f_req_prev.aw);
      if (f_w_stall)  assume (axi_lite_req_i.w_valid && axi_lite_req_i.w == f_req_prev.w);
      if (f_ar_stall) assume (axi_lite_req_i.ar_valid && axi_lite_req_i.ar == f_req_prev.ar);
    end
  end

  // ------------------------------------------------------------------ the write in progress
  logic [31:0] wmask, wbits;
  logic        wr_ro, wr_ctrl_start, wr_mctrl_start, wr_irq_status;
  assign wmask = {{8{w_strb_q[3]}}, {8{w_strb_q[2]}}, {8{w_strb_q[1]}}, {8{w_strb_q[0]}}};
  assign wbits = w_data_q & wmask;
  assign wr_ctrl_start  = wr_en && aw_addr_q == eslam_pkg::REG_CTRL && wbits[0];
  assign wr_mctrl_start = wr_en && aw_addr_q == eslam_pkg::REG_MATCH_CTRL && wbits[0];
  assign wr_irq_status  = wr_en && aw_addr_q == eslam_pkg::REG_IRQ_STATUS;
  // A write that stores nothing: RO, unmapped, misaligned, or CTRL / MATCH_CTRL without a 1.
  assign wr_ro = wr_en && (!is_ok(aw_addr_q) || is_ro(aw_addr_q) ||
                           ((aw_addr_q == eslam_pkg::REG_CTRL || aw_addr_q == eslam_pkg::REG_MATCH_CTRL) &&
                            !wbits[0]));

  // Last cycle's view of what may change a register.
  logic        p_wr_ro, p_ctrl_start, p_mctrl_start, p_irq_wr, p_wr_en, p_busy, p_mbusy;
  logic        p_start_q, p_mstart_q, p_qsrc_mem, p_done, p_mdone, p_done_pulse, p_mdone_pulse;
  logic [11:0] p_aw_addr;
  logic [31:0] p_wbits;
  logic [eslam_pkg::REG_ERROR_FLAGS_BITS-1:0] p_error, p_error_in;
  logic [eslam_pkg::REG_MATCH_ERROR_FLAGS_BITS-1:0] p_merror, p_merror_in;
  logic [3:0]  p_irq_st, p_irq_enable;
  logic [424+eslam_pkg::REG_MATCH_GUIDE_BITS+32:0] p_cfg, cfg;
  assign cfg = {image_base_o, image_stride_o, image_width_o, image_height_o, scratch_base_o,
                scratch_size_o, result_base_o, result_size_o, fast_threshold_o, fast_threshold_low_o,
                max_features_o, map_base_o, map_stride_o, map_count_o, query_base_o, query_stride_o,
                query_count_o, match_result_base_o, match_result_size_o, match_guide_o,
                match_window_o, qsrc_mem_q};
  always @(posedge clk_i) begin
    p_wr_ro       <= wr_ro;
    p_ctrl_start  <= wr_ctrl_start;
    p_mctrl_start <= wr_mctrl_start;
    p_irq_wr  <= wr_irq_status;
    p_wr_en       <= wr_en;
    p_aw_addr     <= aw_addr_q;
    p_wbits       <= wbits;
    p_busy        <= busy_i;
    p_mbusy       <= match_busy_i;
    p_start_q     <= start_q;
    p_mstart_q    <= mstart_q;
    p_qsrc_mem    <= qsrc_mem_q;
    p_done        <= done_q;
    p_mdone       <= mdone_q;
    p_done_pulse  <= done_pulse_i;
    p_mdone_pulse <= match_done_pulse_i;
    p_error       <= error_q;
    p_error_in    <= error_flags_i;
    p_merror      <= merror_q;
    p_merror_in   <= match_error_flags_i;
    p_irq_st  <= irq_status_q;
    p_irq_enable  <= irq_enable_q;
    p_cfg         <= cfg;
  end

  // Last cycle's IRQ_STATUS without the bits its write cleared (W1C).
  logic [3:0] p_irq_keep;
  always @(posedge clk_i) p_irq_keep <= irq_status_q & ~wbits[3:0];

  // The starts last cycle's write asked for, and whether they were refused.
  logic p_start_refused, p_mstart_refused, p_start_taken, p_mstart_taken, p_follow;
  assign p_follow         = !p_qsrc_mem;
  assign p_start_refused  = p_ctrl_start && (p_busy || p_start_q);
  assign p_mstart_refused = p_mctrl_start && (p_mbusy || p_mstart_q || (p_follow && (p_busy || p_start_q)));
  assign p_mstart_taken   = p_mctrl_start && !p_mstart_refused;
  assign p_start_taken    = (p_ctrl_start && !p_start_refused) || (p_mstart_taken && p_follow);

  // IRQ_STATUS events of last cycle.
  logic [3:0] p_irq_set;
  assign p_irq_set = {p_merror_in != '0 || p_mstart_refused, p_mdone_pulse,
                      p_error_in != '0 || p_start_refused, p_done_pulse};

  // ------------------------------------------------------------------ guarantees
  always @* begin
    if (f_on) begin
      a_one_write: assert (f_aw_out <= 2'd1 && f_w_out <= 2'd1 &&
                           (!axi_lite_rsp_o.b_valid || (f_aw_out == 2'd1 && f_w_out == 2'd1)));
      a_one_read: assert (f_ar_out <= 2'd1 && axi_lite_rsp_o.r_valid == (f_ar_out == 2'd1));
      a_b_latency: assert (!f_b_wait || axi_lite_rsp_o.b_valid ||
                           !(f_aw_out != '0 && f_w_out != '0));
      if (axi_lite_rsp_o.b_valid) begin
        a_bresp: assert (axi_lite_rsp_o.b.resp == (is_ok(f_aw_addr) ? 2'b00 : 2'b10));
      end
      if (axi_lite_rsp_o.r_valid) begin
        a_rresp: assert (axi_lite_rsp_o.r.resp == (is_ok(f_ar_addr) ? 2'b00 : 2'b10));
        a_rdata: assert (axi_lite_rsp_o.r.data == (is_ok(f_ar_addr) ? f_rd_value : 32'd0));
      end
      // Invariants.
      a_inv_aw: assert (f_aw_out == 2'(aw_have_q || bvalid_q) && f_w_out == 2'(w_have_q || bvalid_q) &&
                        f_ar_out == 2'(rvalid_q) && !(bvalid_q && (aw_have_q || w_have_q)) &&
                        wr_en == (aw_have_q && w_have_q) && (!aw_have_q || aw_addr_q == f_aw_addr));
    end
    if (f_on && f_past_on) begin
      if (f_b_stall) a_b_stable: assert (axi_lite_rsp_o.b_valid && axi_lite_rsp_o.b == f_rsp_prev.b);
      if (f_r_stall) a_r_stable: assert (axi_lite_rsp_o.r_valid && axi_lite_rsp_o.r == f_rsp_prev.r);
      // Writes that store nothing: only the core's events change anything.
      if (p_wr_ro) begin
        a_ro_write: assert (cfg == p_cfg && irq_enable_q == p_irq_enable && !start_o && !match_start_o &&
                            error_q == (p_error | p_error_in) && merror_q == (p_merror | p_merror_in) &&
                            done_q == (p_done || p_done_pulse) && mdone_q == (p_mdone || p_mdone_pulse) &&
                            irq_status_q == (p_irq_st | p_irq_set));
      end
      // A configuration register changes only by a write to it.
      if (cfg != p_cfg) a_rw_only_own: assert (p_wr_en && is_cfg(p_aw_addr));
      if (irq_enable_q != p_irq_enable) a_irq_enable_own: assert (p_wr_en && p_aw_addr == eslam_pkg::REG_IRQ_ENABLE);
      // W1C.
      if (p_irq_wr) a_w1c: assert (irq_status_q == (p_irq_keep | p_irq_set));
      // START while busy: refused.
      if (p_start_refused) begin
        a_start_busy: assert (!(start_o && !p_mstart_taken) && error_q[eslam_pkg::REG_ERROR_FLAGS_START_WHILE_BUSY_LSB] &&
                              (error_q & p_error) == p_error && done_q == (p_done || p_done_pulse));
      end
      if (p_mstart_refused) begin
        a_mstart_busy: assert (!match_start_o && merror_q[eslam_pkg::REG_MATCH_ERROR_FLAGS_START_WHILE_BUSY_LSB] && (merror_q & p_merror) == p_merror &&
                               mdone_q == (p_mdone || p_mdone_pulse));
      end
      if (p_start_taken) begin
        a_start_ok: assert (start_o && done_q == p_done_pulse &&
                            error_q == (p_error_in | (eslam_pkg::REG_ERROR_FLAGS_BITS'(p_start_refused) <<
                                          eslam_pkg::REG_ERROR_FLAGS_START_WHILE_BUSY_LSB)));
      end
      if (p_mstart_taken) begin
        a_mstart_ok: assert (match_start_o && match_follow_o == p_follow && mdone_q == p_mdone_pulse &&
                             merror_q == p_merror_in);
      end
      a_start_cause: assert ((!start_o || p_start_taken) && (!match_start_o || p_mstart_taken));
    end
  end

endmodule

bind eslam_regfile eslam_regfile_fv u_fv (.*);
