// eslam_axi_arbiter: the AXI interconnect of the accelerator (paper Fig. 3):
// two AXI4 masters, the ORB Extractor (port 0) and the BRIEF Matcher (port 1),
// share the one AXI4 master port to the Zynq HP port.
//
// Job:        AR and AW are granted per burst, round robin when both masters
//             ask in the same cycle (the master not granted last wins), else
//             to the one asking. A grant holds while the address is offered
//             and not accepted (VALID and its payload stay stable downstream).
//             Every accepted AR pushes its master into an order queue; R beats
//             go to the master at the queue's head, which is popped at RLAST.
//             Every accepted AW pushes its master into two queues: W beats are
//             taken from the master at the head of the first (popped at
//             WLAST), B responses go to the head of the second. All bursts use
//             ID 0, so the slave answers in order and the queues are exact.
//             The slave's IDs are passed through (to the masters, which ignore
//             them).
// Latency:    none: the address, data and response paths are combinational
//             muxes (no register stage); W of a burst may pass from the cycle
//             after its AW was accepted.
// Throughput: one AR and one AW per cycle; up to Outstanding read and
//             Outstanding write bursts in flight (further ARs / AWs wait).
// Stalls:     a master not granted sees ARREADY / AWREADY low; W and R / B
//             handshakes are those of the slave, routed.
module eslam_axi_arbiter #(
  parameter int Outstanding = 16   // bursts in flight per direction: a power of two
) (
  input  logic        clk_i,
  input  logic        rst_ni,

  // Upstream: the masters' channels, master k in bits [k]. Payloads:
  // AR / AW {addr[31:0], len[7:0], size[2:0], burst[1:0], lock, cache[3:0], prot[2:0]},
  // W {data[63:0], strb[7:0], last}.
  input  logic [1:0]     s_arvalid_i,
  output logic [1:0]     s_arready_o,
  input  logic [2*53-1:0] s_ar_i,
  output logic [1:0]     s_rvalid_o,
  input  logic [1:0]     s_rready_i,
  input  logic [1:0]     s_awvalid_i,
  output logic [1:0]     s_awready_o,
  input  logic [2*53-1:0] s_aw_i,
  input  logic [1:0]     s_wvalid_i,
  output logic [1:0]     s_wready_o,
  input  logic [2*73-1:0] s_w_i,
  output logic [1:0]     s_bvalid_o,
  input  logic [1:0]     s_bready_i,

  // Downstream: the AXI4 master port (R and B payloads go to both masters).
  output logic        m_axi_arid,
  output logic [31:0] m_axi_araddr,
  output logic [7:0]  m_axi_arlen,
  output logic [2:0]  m_axi_arsize,
  output logic [1:0]  m_axi_arburst,
  output logic        m_axi_arlock,
  output logic [3:0]  m_axi_arcache,
  output logic [2:0]  m_axi_arprot,
  output logic        m_axi_arvalid,
  input  logic        m_axi_arready,
  input  logic        m_axi_rvalid,
  output logic        m_axi_rready,
  input  logic        m_axi_rlast,
  output logic        m_axi_awid,
  output logic [31:0] m_axi_awaddr,
  output logic [7:0]  m_axi_awlen,
  output logic [2:0]  m_axi_awsize,
  output logic [1:0]  m_axi_awburst,
  output logic        m_axi_awlock,
  output logic [3:0]  m_axi_awcache,
  output logic [2:0]  m_axi_awprot,
  output logic        m_axi_awvalid,
  input  logic        m_axi_awready,
  output logic [63:0] m_axi_wdata,
  output logic [7:0]  m_axi_wstrb,
  output logic        m_axi_wlast,
  output logic        m_axi_wvalid,
  input  logic        m_axi_wready,
  input  logic        m_axi_bvalid,
  output logic        m_axi_bready
);

  localparam int AW = 53;               // address channel payload bits
  localparam int WW = 73;               // write data payload bits
  localparam int QW = $clog2(Outstanding);

  if ((1 << QW) != Outstanding || Outstanding < 2) begin : gen_depth_check
    $error("eslam_axi_arbiter: Outstanding must be a power of two, at least 2");
  end

  // Order queues: one bit (the master) per burst.
  logic [Outstanding-1:0] rq_q, wq_q, bq_q;
  logic [QW:0] rq_wr_q, rq_rd_q, wq_wr_q, wq_rd_q, bq_wr_q, bq_rd_q;
  logic        rq_full, rq_empty, wq_full, wq_empty, bq_full, bq_empty;
  logic        r_head, w_head, b_head;

  assign rq_full  = (rq_wr_q - rq_rd_q) == (QW+1)'(Outstanding);
  assign wq_full  = (wq_wr_q - wq_rd_q) == (QW+1)'(Outstanding);
  assign bq_full  = (bq_wr_q - bq_rd_q) == (QW+1)'(Outstanding);
  assign rq_empty = rq_wr_q == rq_rd_q;
  assign wq_empty = wq_wr_q == wq_rd_q;
  assign bq_empty = bq_wr_q == bq_rd_q;
  assign r_head   = rq_q[rq_rd_q[QW-1:0]];
  assign w_head   = wq_q[wq_rd_q[QW-1:0]];
  assign b_head   = bq_q[bq_rd_q[QW-1:0]];

  // ------------------------------------------------------------- address grants
  logic ar_lock_q, ar_sel_q, ar_last_q, ar_sel, ar_fire;
  logic aw_lock_q, aw_sel_q, aw_last_q, aw_sel, aw_fire;

  always_comb begin
    if (ar_lock_q) begin
      ar_sel = ar_sel_q;
    end else if (s_arvalid_i == 2'b11) begin
      ar_sel = !ar_last_q;
    end else begin
      ar_sel = s_arvalid_i[1];
    end
    if (aw_lock_q) begin
      aw_sel = aw_sel_q;
    end else if (s_awvalid_i == 2'b11) begin
      aw_sel = !aw_last_q;
    end else begin
      aw_sel = s_awvalid_i[1];
    end
  end

  logic [AW-1:0] ar_pl, aw_pl;
  logic [WW-1:0] w_pl;
  assign ar_pl = s_ar_i[AW*ar_sel +: AW];
  assign aw_pl = s_aw_i[AW*aw_sel +: AW];
  assign w_pl  = s_w_i[WW*w_head +: WW];

  assign m_axi_arvalid = s_arvalid_i[ar_sel] && !rq_full;
  assign {m_axi_araddr, m_axi_arlen, m_axi_arsize, m_axi_arburst, m_axi_arlock,
          m_axi_arcache, m_axi_arprot} = ar_pl;
  assign m_axi_arid  = 1'b0;
  assign ar_fire     = m_axi_arvalid && m_axi_arready;
  assign s_arready_o = (m_axi_arready && !rq_full) ? (ar_sel ? 2'b10 : 2'b01) : 2'b00;

  assign m_axi_awvalid = s_awvalid_i[aw_sel] && !wq_full && !bq_full;
  assign {m_axi_awaddr, m_axi_awlen, m_axi_awsize, m_axi_awburst, m_axi_awlock,
          m_axi_awcache, m_axi_awprot} = aw_pl;
  assign m_axi_awid  = 1'b0;
  assign aw_fire     = m_axi_awvalid && m_axi_awready;
  assign s_awready_o = (m_axi_awready && !wq_full && !bq_full) ? (aw_sel ? 2'b10 : 2'b01) : 2'b00;

  // ------------------------------------------------------------- data and responses
  logic r_fire_last, w_fire_last, b_fire;

  assign m_axi_rready = !rq_empty && s_rready_i[r_head];
  assign s_rvalid_o   = (!rq_empty && m_axi_rvalid) ? (r_head ? 2'b10 : 2'b01) : 2'b00;
  assign r_fire_last  = m_axi_rvalid && m_axi_rready && m_axi_rlast;

  assign m_axi_wvalid = !wq_empty && s_wvalid_i[w_head];
  assign {m_axi_wdata, m_axi_wstrb, m_axi_wlast} = w_pl;
  assign s_wready_o   = (!wq_empty && m_axi_wready) ? (w_head ? 2'b10 : 2'b01) : 2'b00;
  assign w_fire_last  = m_axi_wvalid && m_axi_wready && m_axi_wlast;

  assign m_axi_bready = !bq_empty && s_bready_i[b_head];
  assign s_bvalid_o   = (!bq_empty && m_axi_bvalid) ? (b_head ? 2'b10 : 2'b01) : 2'b00;
  assign b_fire       = m_axi_bvalid && m_axi_bready;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      ar_lock_q <= 1'b0;
      ar_sel_q  <= 1'b0;
      ar_last_q <= 1'b1;
      aw_lock_q <= 1'b0;
      aw_sel_q  <= 1'b0;
      aw_last_q <= 1'b1;
      rq_wr_q   <= '0;
      rq_rd_q   <= '0;
      wq_wr_q   <= '0;
      wq_rd_q   <= '0;
      bq_wr_q   <= '0;
      bq_rd_q   <= '0;
      rq_q      <= '0;
      wq_q      <= '0;
      bq_q      <= '0;
    end else begin
      ar_lock_q <= m_axi_arvalid && !m_axi_arready;
      ar_sel_q  <= ar_sel;
      aw_lock_q <= m_axi_awvalid && !m_axi_awready;
      aw_sel_q  <= aw_sel;
      if (ar_fire) begin
        ar_last_q <= ar_sel;
        rq_q[rq_wr_q[QW-1:0]] <= ar_sel;
        rq_wr_q <= rq_wr_q + (QW+1)'(1);
      end
      if (aw_fire) begin
        aw_last_q <= aw_sel;
        wq_q[wq_wr_q[QW-1:0]] <= aw_sel;
        bq_q[bq_wr_q[QW-1:0]] <= aw_sel;
        wq_wr_q <= wq_wr_q + (QW+1)'(1);
        bq_wr_q <= bq_wr_q + (QW+1)'(1);
      end
      if (r_fire_last) rq_rd_q <= rq_rd_q + (QW+1)'(1);
      if (w_fire_last) wq_rd_q <= wq_rd_q + (QW+1)'(1);
      if (b_fire)      bq_rd_q <= bq_rd_q + (QW+1)'(1);
    end
  end

`ifndef SYNTHESIS
  a_ar_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      m_axi_arvalid && !m_axi_arready |=> m_axi_arvalid && $stable(m_axi_araddr));
  a_aw_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      m_axi_awvalid && !m_axi_awready |=> m_axi_awvalid && $stable(m_axi_awaddr));
  a_r_expected: assert property (@(posedge clk_i) disable iff (!rst_ni)
      m_axi_rvalid |-> !rq_empty);
  a_b_expected: assert property (@(posedge clk_i) disable iff (!rst_ni)
      m_axi_bvalid |-> !bq_empty);
`endif

endmodule
