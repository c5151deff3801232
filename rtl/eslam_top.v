// eslam_top: the eSLAM accelerator as Vivado packages it (fpga/vivado,
// package_ip.tcl) and the verilated harness drives it (sim/rtl_accelerator):
// eslam_core with its two AXI ports as the flat Xilinx wires, from whose names
// the IP packager infers the interfaces:
//   s_axi_*  AXI4-Lite slave, the registers (GP port): eslam_pkg::axi_lite_req_t
//            / axi_lite_rsp_t of eslam_core
//   m_axi_*  AXI4 master, the buffers in memory (HP port): eslam_pkg::axi_req_t
//            / axi_rsp_t of eslam_core
//   irq_o    the interrupt, level high
//
// Job:        wiring only: each struct port of eslam_core is the concatenation
//             of its wires in the order of the struct's members (highest
//             first). What the accelerator does, its register map, latency,
//             throughput and stalls: eslam_core, eslam_regfile.
// Ports:      plain Verilog with literal widths, because the IP packager takes
//             a Verilog or VHDL top (UG1118, top-level HDL requirements), not a
//             SystemVerilog one whose widths come from a package. The widths
//             are eslam_pkg's: REG_ADDR_BITS 12, AXI_LITE_DATA_BITS 32,
//             AXI_ADDR_BITS 32, AXI_DATA_BITS 64, AXI_ID_BITS 1 (`make lint`
//             fails on a concatenation wider or narrower than its struct).
module eslam_top #(
  // Pixels a clock through the ORB Extractor's level pipeline: 1, 2 or 4
  // (docs/rtl-architecture.md, the table of configurations). 4, the default,
  // takes 99.8 % of a Zynq-7020's LUTs by Yosys's count: 1 or 2 there.
  parameter integer EXTRACT_LANES = 4
) (
  input  wire        clk_i,
  input  wire        rst_ni,

  // AXI4-Lite slave: registers, 2**12 bytes. Address channels, write | read:
  input  wire [11:0] s_axi_awaddr,  s_axi_araddr,
  input  wire        s_axi_awvalid, s_axi_arvalid,
  output wire        s_axi_awready, s_axi_arready,
  // ... write data (W), write response (B) and read data (R):
  input  wire [31:0] s_axi_wdata,
  output wire [31:0] s_axi_rdata,
  input  wire [3:0]  s_axi_wstrb,
  input  wire        s_axi_wvalid, s_axi_bready, s_axi_rready,
  output wire        s_axi_wready, s_axi_bvalid, s_axi_rvalid,
  output wire [1:0]  s_axi_bresp,  s_axi_rresp,

  // AXI4 master: image, scratch and result buffers (64-bit data). Address
  // channels, write | read:
  output wire        m_axi_awid,    m_axi_arid,
  output wire [31:0] m_axi_awaddr,  m_axi_araddr,
  output wire [7:0]  m_axi_awlen,   m_axi_arlen,
  output wire [2:0]  m_axi_awsize,  m_axi_arsize,
  output wire [1:0]  m_axi_awburst, m_axi_arburst,
  output wire        m_axi_awlock,  m_axi_arlock,
  output wire [3:0]  m_axi_awcache, m_axi_arcache,
  output wire [2:0]  m_axi_awprot,  m_axi_arprot,
  output wire        m_axi_awvalid, m_axi_arvalid,
  input  wire        m_axi_awready, m_axi_arready,
  // ... write data (W), write response (B) and read data (R):
  output wire [63:0] m_axi_wdata,
  input  wire [63:0] m_axi_rdata,
  output wire [7:0]  m_axi_wstrb,
  output wire        m_axi_wlast,  m_axi_wvalid, m_axi_bready, m_axi_rready,
  input  wire        m_axi_wready, m_axi_bvalid, m_axi_bid,    m_axi_rvalid, m_axi_rid, m_axi_rlast,
  input  wire [1:0]  m_axi_bresp,  m_axi_rresp,

  output wire        irq_o
);

  eslam_core #(.ExtractLanes(EXTRACT_LANES)) u_core (
    .clk_i          (clk_i),
    .rst_ni         (rst_ni),
    // axi_lite_req_t {aw {addr}, aw_valid, w {data, strb}, w_valid, b_ready,
    //                 ar {addr}, ar_valid, r_ready}
    .axi_lite_req_i ({s_axi_awaddr, s_axi_awvalid,
                      s_axi_wdata, s_axi_wstrb, s_axi_wvalid,
                      s_axi_bready,
                      s_axi_araddr, s_axi_arvalid,
                      s_axi_rready}),
    // axi_lite_rsp_t {aw_ready, w_ready, b {resp}, b_valid, ar_ready,
    //                 r {data, resp}, r_valid}
    .axi_lite_rsp_o ({s_axi_awready, s_axi_wready,
                      s_axi_bresp, s_axi_bvalid,
                      s_axi_arready,
                      s_axi_rdata, s_axi_rresp, s_axi_rvalid}),
    // axi_req_t {aw {id, addr, len, size, burst, lock, cache, prot}, aw_valid,
    //            w {data, strb, last}, w_valid, b_ready, ar {as aw}, ar_valid,
    //            r_ready}
    .axi_req_o      ({m_axi_awid, m_axi_awaddr, m_axi_awlen, m_axi_awsize, m_axi_awburst,
                      m_axi_awlock, m_axi_awcache, m_axi_awprot, m_axi_awvalid,
                      m_axi_wdata, m_axi_wstrb, m_axi_wlast, m_axi_wvalid,
                      m_axi_bready,
                      m_axi_arid, m_axi_araddr, m_axi_arlen, m_axi_arsize, m_axi_arburst,
                      m_axi_arlock, m_axi_arcache, m_axi_arprot, m_axi_arvalid,
                      m_axi_rready}),
    // axi_rsp_t {aw_ready, ar_ready, w_ready, b_valid, b {id, resp}, r_valid,
    //            r {id, data, resp, last}}
    .axi_rsp_i      ({m_axi_awready, m_axi_arready, m_axi_wready,
                      m_axi_bvalid, m_axi_bid, m_axi_bresp,
                      m_axi_rvalid, m_axi_rid, m_axi_rdata, m_axi_rresp, m_axi_rlast}),
    .irq_o          (irq_o)
  );

endmodule
