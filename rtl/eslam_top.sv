// eslam_top: the eSLAM accelerator as the ARM sees it (paper Fig. 3): the
// AXI4-Lite register file on the GP port, the ORB Extractor with its AXI4
// master on the HP port, and an interrupt. (The BRIEF Matcher joins here in a
// later step.)
//
// Job:        the register file (eslam_regfile: map, access types and SLVERR
//             rules in its header, one source in eslam_pkg REG_*) configures
//             and starts eslam_orb_extractor; its done and error flags come
//             back as STATUS, ERROR_FLAGS, FEATURE_COUNT and CYCLES, and as
//             irq_o (level, IRQ_STATUS & IRQ_ENABLE).
// Latency:    a 640x480 frame takes about 790,000 cycles (docs/performance.md).
// Throughput: one run at a time; START while busy is ignored and flagged.
// Stalls:     AXI stalls on either port only slow the run.
module eslam_top (
  input  logic        clk_i,
  input  logic        rst_ni,

  // AXI4-Lite slave: registers.
  input  logic [eslam_pkg::REG_ADDR_BITS-1:0] s_axi_awaddr,
  input  logic        s_axi_awvalid,
  output logic        s_axi_awready,
  input  logic [31:0] s_axi_wdata,
  input  logic [3:0]  s_axi_wstrb,
  input  logic        s_axi_wvalid,
  output logic        s_axi_wready,
  output logic [1:0]  s_axi_bresp,
  output logic        s_axi_bvalid,
  input  logic        s_axi_bready,
  input  logic [eslam_pkg::REG_ADDR_BITS-1:0] s_axi_araddr,
  input  logic        s_axi_arvalid,
  output logic        s_axi_arready,
  output logic [31:0] s_axi_rdata,
  output logic [1:0]  s_axi_rresp,
  output logic        s_axi_rvalid,
  input  logic        s_axi_rready,

  // AXI4 master: image, scratch and result buffers (64-bit data).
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
  input  logic        m_axi_rid,
  input  logic [63:0] m_axi_rdata,
  input  logic [1:0]  m_axi_rresp,
  input  logic        m_axi_rlast,
  input  logic        m_axi_rvalid,
  output logic        m_axi_rready,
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
  input  logic        m_axi_bid,
  input  logic [1:0]  m_axi_bresp,
  input  logic        m_axi_bvalid,
  output logic        m_axi_bready,

  output logic        irq_o
);

  logic        start, busy, done;
  logic [31:0] image_base, scratch_base, scratch_size, result_base, result_size;
  logic [eslam_pkg::REG_IMAGE_STRIDE_BITS-1:0]  image_stride;
  logic [eslam_pkg::REG_IMAGE_WIDTH_BITS-1:0]   image_width;
  logic [eslam_pkg::REG_IMAGE_HEIGHT_BITS-1:0]  image_height;
  logic [7:0]  thresh_hi, thresh_lo;
  logic [eslam_pkg::REG_MAX_FEATURES_BITS-1:0]  max_features;
  logic [8:0]  errors;
  logic [31:0] feature_count, cycles;

  eslam_regfile u_regs (
    .clk_i, .rst_ni,
    .s_axi_awaddr, .s_axi_awvalid, .s_axi_awready, .s_axi_wdata, .s_axi_wstrb, .s_axi_wvalid,
    .s_axi_wready, .s_axi_bresp, .s_axi_bvalid, .s_axi_bready, .s_axi_araddr, .s_axi_arvalid,
    .s_axi_arready, .s_axi_rdata, .s_axi_rresp, .s_axi_rvalid, .s_axi_rready,
    .start_o(start), .image_base_o(image_base), .image_stride_o(image_stride),
    .image_width_o(image_width), .image_height_o(image_height),
    .scratch_base_o(scratch_base), .scratch_size_o(scratch_size),
    .result_base_o(result_base), .result_size_o(result_size),
    .fast_threshold_o(thresh_hi), .fast_threshold_low_o(thresh_lo),
    .max_features_o(max_features),
    .busy_i(busy), .done_pulse_i(done),
    .error_flags_i(eslam_pkg::REG_ERROR_FLAGS_BITS'(done ? errors : 9'd0)),
    .feature_count_i(eslam_pkg::REG_FEATURE_COUNT_BITS'(feature_count)),
    .cycles_i(eslam_pkg::REG_CYCLES_BITS'(cycles)),
    .irq_o
  );

  // At most MAX_FEATURES records: the count fits the register.
  logic unused_count;
  assign unused_count = ^feature_count[31:eslam_pkg::REG_FEATURE_COUNT_BITS];

  eslam_orb_extractor u_extractor (
    .clk_i, .rst_ni, .start_i(start),
    .image_base_i(image_base), .image_stride_i(32'(image_stride)),
    .image_width_i(12'(image_width)), .image_height_i(12'(image_height)),
    .scratch_base_i(scratch_base), .scratch_size_i(scratch_size),
    .result_base_i(result_base), .result_size_i(result_size),
    .thresh_hi_i(thresh_hi), .thresh_lo_i(thresh_lo), .max_features_i(12'(max_features)),
    .busy_o(busy), .done_o(done), .error_o(errors), .feature_count_o(feature_count),
    .cycles_o(cycles),
    .m_axi_arid, .m_axi_araddr, .m_axi_arlen, .m_axi_arsize, .m_axi_arburst, .m_axi_arlock,
    .m_axi_arcache, .m_axi_arprot, .m_axi_arvalid, .m_axi_arready, .m_axi_rid, .m_axi_rdata,
    .m_axi_rresp, .m_axi_rlast, .m_axi_rvalid, .m_axi_rready,
    .m_axi_awid, .m_axi_awaddr, .m_axi_awlen, .m_axi_awsize, .m_axi_awburst, .m_axi_awlock,
    .m_axi_awcache, .m_axi_awprot, .m_axi_awvalid, .m_axi_awready, .m_axi_wdata, .m_axi_wstrb,
    .m_axi_wlast, .m_axi_wvalid, .m_axi_wready, .m_axi_bid, .m_axi_bresp, .m_axi_bvalid,
    .m_axi_bready
  );

endmodule
