// eslam_axi_arbiter_fv: the formal properties of eslam_axi_arbiter
// (tests/formal/README.md; issue 21), bound into the design by
// tests/formal/formal.py. The bounded wait of the round robin is proved on
// eslam_axi_grant (eslam_axi_grant_fv), whose environment this module checks
// (a_grant_env).
//
// Environment (assume, inputs only): reset in the first cycle, then none.
// Each master keeps AxVALID and the payload until AxREADY, and WVALID and W
// until WREADY (AXI4 A3.2.1). The slave sends an R beat only while an AR it
// accepted has not had its RLAST, and a B only for a burst whose AW it
// accepted and whose WLAST it took (A3.3.1). Everything else (the masters'
// RREADY / BREADY, their W before or after AW, all READYs of the slave, the
// payloads) is free.
//
// Guarantees (assert), with the reference order queues (the master of every
// AR / AW in the order the slave accepted them):
//   a_ar_one, a_aw_one    a downstream AR (AW) handshake is exactly one master's
//                         AR (AW) handshake, with that master's payload (ID 0)
//   a_r_route             an R beat goes to the master of the oldest AR without
//                         RLAST, only to it, with the slave's payload, and its
//                         RREADY is that master's: each beat reaches its master
//                         once (none lost, none duplicated), in order
//   a_w_route             the W beats passed are those of the master of the
//                         oldest AW without WLAST, with its payload and READY;
//                         no W beat passes without an AW
//   a_b_route             a B response goes to the master of the oldest AW
//                         without B, as for R
//   a_outstanding         at most Outstanding read and write bursts in flight
//   a_ar_busy, a_aw_busy  work conserving: a master asks and there is room, so
//                         an address is offered downstream
//   a_ar_stable, a_aw_stable  downstream VALID held until READY, payload stable
// Internal invariants (a_inv_*): the design's queues equal the reference's.
module eslam_axi_arbiter_fv #(
  parameter int Outstanding = 16
) (
  input logic                clk_i, rst_ni,
  input eslam_pkg::axi_req_t slv0_req_i, slv1_req_i, mst_req_o,
  input eslam_pkg::axi_rsp_t slv0_rsp_o, slv1_rsp_o, mst_rsp_i,
  // Internal state (invariants only) and the grants' wiring.
  input logic [Outstanding-1:0]       rq_q, wq_q, bq_q,
  input logic [$clog2(Outstanding):0] rq_wr_q, rq_rd_q, wq_wr_q, wq_rd_q, bq_wr_q, bq_rd_q,
  input logic                         ar_sel, aw_sel, ar_fire, aw_fire
);

  localparam int QW = $clog2(Outstanding);

  // ------------------------------------------------------------------ reset
  logic f_on, f_past_on;   // after the reset cycle; and a cycle ago
  eslam_fv_reset u_fv_reset (.clk_i, .rst_ni, .on_o(f_on), .past_on_o(f_past_on));

  // ------------------------------------------------------------------ handshakes
  // Master k in bit k (Yosys 0.23 misreads a member of an array element).
  logic [1:0] ar_v, aw_v, w_v, r_rdy, b_rdy, ar_rdy, aw_rdy, w_rdy, r_v, b_v;
  assign ar_v   = {slv1_req_i.ar_valid, slv0_req_i.ar_valid};
  assign aw_v   = {slv1_req_i.aw_valid, slv0_req_i.aw_valid};
  assign w_v    = {slv1_req_i.w_valid, slv0_req_i.w_valid};
  assign r_rdy  = {slv1_req_i.r_ready, slv0_req_i.r_ready};
  assign b_rdy  = {slv1_req_i.b_ready, slv0_req_i.b_ready};
  assign ar_rdy = {slv1_rsp_o.ar_ready, slv0_rsp_o.ar_ready};
  assign aw_rdy = {slv1_rsp_o.aw_ready, slv0_rsp_o.aw_ready};
  assign w_rdy  = {slv1_rsp_o.w_ready, slv0_rsp_o.w_ready};
  assign r_v    = {slv1_rsp_o.r_valid, slv0_rsp_o.r_valid};
  assign b_v    = {slv1_rsp_o.b_valid, slv0_rsp_o.b_valid};
  logic [1:0] ar_hs, aw_hs, w_hs, r_hs, b_hs;
  assign ar_hs = ar_v & ar_rdy;
  assign aw_hs = aw_v & aw_rdy;
  assign w_hs  = w_v & w_rdy;
  assign r_hs  = r_v & r_rdy;
  assign b_hs  = b_v & b_rdy;
  logic m_ar, m_aw, m_w, m_wlast, m_r, m_rlast, m_b;
  assign m_ar    = mst_req_o.ar_valid && mst_rsp_i.ar_ready;
  assign m_aw    = mst_req_o.aw_valid && mst_rsp_i.aw_ready;
  assign m_w     = mst_req_o.w_valid && mst_rsp_i.w_ready;
  assign m_wlast = m_w && mst_req_o.w.last;
  assign m_r     = mst_rsp_i.r_valid && mst_req_o.r_ready;
  assign m_rlast = m_r && mst_rsp_i.r.last;
  assign m_b     = mst_rsp_i.b_valid && mst_req_o.b_ready;

  // ------------------------------------------------------------------ reference queues
  // The master of each burst, in the slave's order: R (popped at RLAST), W
  // (popped at WLAST), B (popped at B).
  logic [Outstanding-1:0] f_rq, f_wq, f_bq;
  logic [QW:0] f_rq_wr, f_rq_rd, f_wq_wr, f_wq_rd, f_bq_wr, f_bq_rd;
  logic [QW:0] f_r_n, f_w_n, f_b_n, f_b_wdone;   // in flight; B due (WLAST taken)
  logic f_r_head, f_w_head, f_b_head;
  assign f_r_n    = f_rq_wr - f_rq_rd;
  assign f_w_n    = f_wq_wr - f_wq_rd;
  assign f_b_n    = f_bq_wr - f_bq_rd;
  assign f_b_wdone = f_wq_rd - f_bq_rd;
  assign f_r_head = f_rq[f_rq_rd[QW-1:0]];
  assign f_w_head = f_wq[f_wq_rd[QW-1:0]];
  assign f_b_head = f_bq[f_bq_rd[QW-1:0]];

  eslam_pkg::axi_req_t f_req0_prev, f_req1_prev, f_mst_prev;
  logic [1:0] f_ar_stall, f_aw_stall, f_w_stall;
  logic f_mar_stall, f_maw_stall;

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      f_rq_wr <= '0;
      f_rq_rd <= '0;
      f_wq_wr <= '0;
      f_wq_rd <= '0;
      f_bq_wr <= '0;
      f_bq_rd <= '0;
      f_rq    <= '0;
      f_wq    <= '0;
      f_bq    <= '0;
      f_ar_stall <= '0;
      f_aw_stall <= '0;
      f_w_stall  <= '0;
      f_mar_stall <= 1'b0;
      f_maw_stall <= 1'b0;
    end else begin
      if (m_ar) begin
        f_rq[f_rq_wr[QW-1:0]] <= ar_hs[1];
        f_rq_wr <= f_rq_wr + 1'b1;
      end
      if (m_aw) begin
        f_wq[f_wq_wr[QW-1:0]] <= aw_hs[1];
        f_bq[f_bq_wr[QW-1:0]] <= aw_hs[1];
        f_wq_wr <= f_wq_wr + 1'b1;
        f_bq_wr <= f_bq_wr + 1'b1;
      end
      if (m_rlast) f_rq_rd <= f_rq_rd + 1'b1;
      if (m_wlast) f_wq_rd <= f_wq_rd + 1'b1;
      if (m_b)     f_bq_rd <= f_bq_rd + 1'b1;
      f_ar_stall <= ar_v & ~ar_rdy;
      f_aw_stall <= aw_v & ~aw_rdy;
      f_w_stall  <= w_v & ~w_rdy;
      f_mar_stall <= mst_req_o.ar_valid && !mst_rsp_i.ar_ready;
      f_maw_stall <= mst_req_o.aw_valid && !mst_rsp_i.aw_ready;
    end
    f_req0_prev <= slv0_req_i;
    f_req1_prev <= slv1_req_i;
    f_mst_prev    <= mst_req_o;
  end

  // ------------------------------------------------------------------ environment
  always @* begin
    if (f_on && f_past_on) begin
      if (f_ar_stall[0]) assume (slv0_req_i.ar_valid && slv0_req_i.ar == f_req0_prev.ar);
      if (f_ar_stall[1]) assume (slv1_req_i.ar_valid && slv1_req_i.ar == f_req1_prev.ar);
      if (f_aw_stall[0]) assume (slv0_req_i.aw_valid && slv0_req_i.aw == f_req0_prev.aw);
      if (f_aw_stall[1]) assume (slv1_req_i.aw_valid && slv1_req_i.aw == f_req1_prev.aw);
      if (f_w_stall[0])  assume (slv0_req_i.w_valid && slv0_req_i.w == f_req0_prev.w);
      if (f_w_stall[1])  assume (slv1_req_i.w_valid && slv1_req_i.w == f_req1_prev.w);
    end
    if (f_on) begin
      if (mst_rsp_i.r_valid) assume (f_r_n != '0);
      if (mst_rsp_i.b_valid) assume (f_b_n != '0 && f_b_wdone != '0);
    end
  end

  // ------------------------------------------------------------------ guarantees
  eslam_pkg::axi_ar_chan_t ar0, ar1, aw0, aw1;
  always @* begin
    ar0 = slv0_req_i.ar;
    ar0.id = '0;
    ar1 = slv1_req_i.ar;
    ar1.id = '0;
    aw0 = slv0_req_i.aw;
    aw0.id = '0;
    aw1 = slv1_req_i.aw;
    aw1.id = '0;
  end

  always @* begin
    if (f_on) begin
      // Addresses: one downstream handshake is one master's, with its payload.
      a_ar_one: assert (ar_hs != 2'b11 && (m_ar == (ar_hs != 2'b00)) &&
                        (!ar_hs[0] || mst_req_o.ar == ar0) && (!ar_hs[1] || mst_req_o.ar == ar1));
      a_aw_one: assert (aw_hs != 2'b11 && (m_aw == (aw_hs != 2'b00)) &&
                        (!aw_hs[0] || mst_req_o.aw == aw0) && (!aw_hs[1] || mst_req_o.aw == aw1));
      // R: to the master of the oldest open AR, only there, with the slave's payload.
      a_r_route: assert (r_v[f_r_head] == mst_rsp_i.r_valid && !r_v[!f_r_head] &&
                         (!mst_rsp_i.r_valid || mst_req_o.r_ready == r_rdy[f_r_head]) &&
                         slv0_rsp_o.r == mst_rsp_i.r && slv1_rsp_o.r == mst_rsp_i.r &&
                         (r_hs != 2'b00) == m_r && r_hs != 2'b11);
      // W: from the master of the oldest AW without WLAST, only from it.
      a_w_route: assert ((!mst_req_o.w_valid || (f_w_n != '0 && w_v[f_w_head] &&
                                                 mst_req_o.w == (f_w_head ? slv1_req_i.w : slv0_req_i.w))) &&
                         (f_w_n == '0 || mst_req_o.w_valid == w_v[f_w_head]) &&
                         (!w_hs[0] || (f_w_n != '0 && f_w_head == 1'b0)) &&
                         (!w_hs[1] || (f_w_n != '0 && f_w_head == 1'b1)) &&
                         (w_hs != 2'b00) == m_w && w_hs != 2'b11);
      // B: to the master of the oldest AW without B.
      a_b_route: assert (b_v[f_b_head] == mst_rsp_i.b_valid && !b_v[!f_b_head] &&
                         (!mst_rsp_i.b_valid || mst_req_o.b_ready == b_rdy[f_b_head]) &&
                         slv0_rsp_o.b == mst_rsp_i.b && slv1_rsp_o.b == mst_rsp_i.b &&
                         (b_hs != 2'b00) == m_b && b_hs != 2'b11);
      a_outstanding: assert (f_r_n <= (QW+1)'(Outstanding) && f_w_n <= (QW+1)'(Outstanding) &&
                             f_b_n <= (QW+1)'(Outstanding) && f_b_wdone <= f_b_n && f_w_n <= f_b_n);
      if (ar_v != 2'b00 && f_r_n != (QW+1)'(Outstanding)) begin
        a_ar_busy: assert (mst_req_o.ar_valid);
      end
      if (aw_v != 2'b00 && f_b_n != (QW+1)'(Outstanding)) begin
        a_aw_busy: assert (mst_req_o.aw_valid);
      end
      // The grants' environment (eslam_axi_grant_fv): a fire or a hold is of
      // the master granted and asking.
      a_grant_env: assert ((!ar_fire || ar_v[ar_sel]) && (!aw_fire || aw_v[aw_sel]) &&
                           (!mst_req_o.ar_valid || ar_v[ar_sel]) &&
                           (!mst_req_o.aw_valid || aw_v[aw_sel]) &&
                           (ar_fire == m_ar) && (aw_fire == m_aw));
    end
  end

  always @* begin
    if (f_on && f_past_on) begin
      if (f_mar_stall) a_ar_stable: assert (mst_req_o.ar_valid && mst_req_o.ar == f_mst_prev.ar);
      if (f_maw_stall) a_aw_stable: assert (mst_req_o.aw_valid && mst_req_o.aw == f_mst_prev.aw);
    end
  end

  // ------------------------------------------------------------------ invariants
  always @* begin
    if (f_on) begin
      a_inv_ptr: assert (rq_wr_q == f_rq_wr && rq_rd_q == f_rq_rd && wq_wr_q == f_wq_wr &&
                         wq_rd_q == f_wq_rd && bq_wr_q == f_bq_wr && bq_rd_q == f_bq_rd &&
                         f_wq_wr == f_bq_wr);
    end
  end
  for (genvar k = 0; k < Outstanding; k++) begin : g_q
    logic [QW-1:0] rel_r, rel_w, rel_b;
    assign rel_r = QW'(k) - f_rq_rd[QW-1:0];
    assign rel_w = QW'(k) - f_wq_rd[QW-1:0];
    assign rel_b = QW'(k) - f_bq_rd[QW-1:0];
    always @* begin
      if (f_on) begin
        if ((QW+1)'(rel_r) < f_r_n) assert (rq_q[k] == f_rq[k]);
        if ((QW+1)'(rel_w) < f_w_n) assert (wq_q[k] == f_wq[k]);
        if ((QW+1)'(rel_b) < f_b_n) assert (bq_q[k] == f_bq[k]);
        // The W queue is the tail of the B queue: the same masters.
        if ((QW+1)'(rel_w) < f_w_n) assert (f_wq[k] == f_bq[k]);
      end
    end
  end

endmodule

bind eslam_axi_arbiter eslam_axi_arbiter_fv #(.Outstanding(Outstanding)) u_fv (.*);
