// eslam_top: the eSLAM accelerator as the ARM sees it (paper Fig. 3): the
// AXI4-Lite register file on the GP port; the ORB Extractor and the BRIEF
// Matcher, whose AXI4 masters share the HP port through eslam_axi_arbiter; an
// interrupt.
//
// Job:        the register file (eslam_regfile: map, access types and SLVERR
//             rules in its header, one source in eslam_pkg REG_*) configures
//             and starts eslam_orb_extractor and eslam_brief_matcher; their
//             done and error flags come back as STATUS / MATCH_STATUS,
//             ERROR_FLAGS / MATCH_ERROR_FLAGS, the counts and cycles, and as
//             irq_o (level, IRQ_STATUS & IRQ_ENABLE). The extractor hands the
//             descriptors of its kept features to the matcher as it writes
//             their records (the paper's FE -> FM path without the CPU).
// Latency:    a 640x480 frame takes about 790,000 cycles to extract; matching
//             1024 x 1024 about 141,000 from memory, or 131,000 after the
//             extraction when following it (docs/performance.md).
// Throughput: one extraction and one matching run at a time (they may overlap
//             when the matcher reads its queries from memory); START while
//             busy is ignored and flagged.
// Stalls:     AXI stalls on either port only slow the runs.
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

  logic        m_start, m_follow, m_busy, m_done;
  logic [31:0] map_base, query_base, m_result_base, m_result_size;
  logic [eslam_pkg::REG_MAP_STRIDE_BITS-1:0]   map_stride;
  logic [eslam_pkg::REG_MAP_COUNT_BITS-1:0]    map_count;
  logic [eslam_pkg::REG_QUERY_STRIDE_BITS-1:0] query_stride;
  logic [eslam_pkg::REG_QUERY_COUNT_BITS-1:0]  query_count;
  logic [6:0]  m_errors;
  logic [31:0] m_count, m_cycles;

  logic        desc_valid;
  logic [255:0] desc;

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
    .match_start_o(m_start), .match_follow_o(m_follow),
    .map_base_o(map_base), .map_stride_o(map_stride), .map_count_o(map_count),
    .query_base_o(query_base), .query_stride_o(query_stride), .query_count_o(query_count),
    .match_result_base_o(m_result_base), .match_result_size_o(m_result_size),
    .busy_i(busy), .done_pulse_i(done),
    .error_flags_i(eslam_pkg::REG_ERROR_FLAGS_BITS'(done ? errors : 9'd0)),
    .feature_count_i(eslam_pkg::REG_FEATURE_COUNT_BITS'(feature_count)),
    .cycles_i(eslam_pkg::REG_CYCLES_BITS'(cycles)),
    .match_busy_i(m_busy), .match_done_pulse_i(m_done),
    .match_error_flags_i(eslam_pkg::REG_MATCH_ERROR_FLAGS_BITS'(m_done ? m_errors : 7'd0)),
    .match_count_i(eslam_pkg::REG_MATCH_COUNT_BITS'(m_count)),
    .match_cycles_i(eslam_pkg::REG_MATCH_CYCLES_BITS'(m_cycles)),
    .irq_o
  );

  // At most MAX_FEATURES records each: the counts fit their registers.
  logic unused_count;
  assign unused_count = ^{feature_count[31:eslam_pkg::REG_FEATURE_COUNT_BITS],
                          m_count[31:eslam_pkg::REG_MATCH_COUNT_BITS]};

  // The two masters' channels, packed for the arbiter (port 0 extractor, 1 matcher).
  logic [1:0]     ar_valid, ar_ready, r_valid, r_ready, aw_valid, aw_ready;
  logic [1:0]     w_valid, w_ready, b_valid, b_ready;
  logic [2*53-1:0] ar_pl, aw_pl;
  logic [2*73-1:0] w_pl;
  logic [1:0]     arid_u, awid_u;

  logic [31:0] e_araddr, e_awaddr, x_araddr, x_awaddr;
  logic [7:0]  e_arlen, e_awlen, x_arlen, x_awlen;
  logic [2:0]  e_arsize, e_awsize, x_arsize, x_awsize, e_arprot, e_awprot, x_arprot, x_awprot;
  logic [1:0]  e_arburst, e_awburst, x_arburst, x_awburst;
  logic        e_arlock, e_awlock, x_arlock, x_awlock;
  logic [3:0]  e_arcache, e_awcache, x_arcache, x_awcache;
  logic [63:0] e_wdata, x_wdata;
  logic [7:0]  e_wstrb, x_wstrb;
  logic        e_wlast, x_wlast;

  assign ar_pl = {x_araddr, x_arlen, x_arsize, x_arburst, x_arlock, x_arcache, x_arprot,
                  e_araddr, e_arlen, e_arsize, e_arburst, e_arlock, e_arcache, e_arprot};
  assign aw_pl = {x_awaddr, x_awlen, x_awsize, x_awburst, x_awlock, x_awcache, x_awprot,
                  e_awaddr, e_awlen, e_awsize, e_awburst, e_awlock, e_awcache, e_awprot};
  assign w_pl  = {x_wdata, x_wstrb, x_wlast, e_wdata, e_wstrb, e_wlast};

  logic unused_ids;
  assign unused_ids = ^{arid_u, awid_u};

  eslam_orb_extractor u_extractor (
    .clk_i, .rst_ni, .start_i(start),
    .image_base_i(image_base), .image_stride_i(32'(image_stride)),
    .image_width_i(12'(image_width)), .image_height_i(12'(image_height)),
    .scratch_base_i(scratch_base), .scratch_size_i(scratch_size),
    .result_base_i(result_base), .result_size_i(result_size),
    .thresh_hi_i(thresh_hi), .thresh_lo_i(thresh_lo), .max_features_i(12'(max_features)),
    .busy_o(busy), .done_o(done), .error_o(errors), .feature_count_o(feature_count),
    .cycles_o(cycles),
    .desc_valid_o(desc_valid), .desc_o(desc),
    .m_axi_arid(arid_u[0]), .m_axi_araddr(e_araddr), .m_axi_arlen(e_arlen),
    .m_axi_arsize(e_arsize), .m_axi_arburst(e_arburst), .m_axi_arlock(e_arlock),
    .m_axi_arcache(e_arcache), .m_axi_arprot(e_arprot), .m_axi_arvalid(ar_valid[0]),
    .m_axi_arready(ar_ready[0]), .m_axi_rid, .m_axi_rdata, .m_axi_rresp, .m_axi_rlast,
    .m_axi_rvalid(r_valid[0]), .m_axi_rready(r_ready[0]),
    .m_axi_awid(awid_u[0]), .m_axi_awaddr(e_awaddr), .m_axi_awlen(e_awlen),
    .m_axi_awsize(e_awsize), .m_axi_awburst(e_awburst), .m_axi_awlock(e_awlock),
    .m_axi_awcache(e_awcache), .m_axi_awprot(e_awprot), .m_axi_awvalid(aw_valid[0]),
    .m_axi_awready(aw_ready[0]), .m_axi_wdata(e_wdata), .m_axi_wstrb(e_wstrb),
    .m_axi_wlast(e_wlast), .m_axi_wvalid(w_valid[0]), .m_axi_wready(w_ready[0]),
    .m_axi_bid, .m_axi_bresp, .m_axi_bvalid(b_valid[0]), .m_axi_bready(b_ready[0])
  );

  eslam_brief_matcher u_matcher (
    .clk_i, .rst_ni, .start_i(m_start), .follow_i(m_follow),
    .map_base_i(map_base), .map_stride_i(16'(map_stride)), .map_count_i(24'(map_count)),
    .query_base_i(query_base), .query_stride_i(16'(query_stride)),
    .query_count_i(12'(query_count)),
    .result_base_i(m_result_base), .result_size_i(m_result_size),
    .ext_desc_valid_i(desc_valid), .ext_desc_i(desc), .ext_done_i(done),
    .ext_error_i(errors != 9'd0),
    .busy_o(m_busy), .done_o(m_done), .error_o(m_errors), .match_count_o(m_count),
    .cycles_o(m_cycles),
    .m_axi_arid(arid_u[1]), .m_axi_araddr(x_araddr), .m_axi_arlen(x_arlen),
    .m_axi_arsize(x_arsize), .m_axi_arburst(x_arburst), .m_axi_arlock(x_arlock),
    .m_axi_arcache(x_arcache), .m_axi_arprot(x_arprot), .m_axi_arvalid(ar_valid[1]),
    .m_axi_arready(ar_ready[1]), .m_axi_rid, .m_axi_rdata, .m_axi_rresp, .m_axi_rlast,
    .m_axi_rvalid(r_valid[1]), .m_axi_rready(r_ready[1]),
    .m_axi_awid(awid_u[1]), .m_axi_awaddr(x_awaddr), .m_axi_awlen(x_awlen),
    .m_axi_awsize(x_awsize), .m_axi_awburst(x_awburst), .m_axi_awlock(x_awlock),
    .m_axi_awcache(x_awcache), .m_axi_awprot(x_awprot), .m_axi_awvalid(aw_valid[1]),
    .m_axi_awready(aw_ready[1]), .m_axi_wdata(x_wdata), .m_axi_wstrb(x_wstrb),
    .m_axi_wlast(x_wlast), .m_axi_wvalid(w_valid[1]), .m_axi_wready(w_ready[1]),
    .m_axi_bid, .m_axi_bresp, .m_axi_bvalid(b_valid[1]), .m_axi_bready(b_ready[1])
  );

  eslam_axi_arbiter u_arbiter (
    .clk_i, .rst_ni,
    .s_arvalid_i(ar_valid), .s_arready_o(ar_ready), .s_ar_i(ar_pl),
    .s_rvalid_o(r_valid), .s_rready_i(r_ready),
    .s_awvalid_i(aw_valid), .s_awready_o(aw_ready), .s_aw_i(aw_pl),
    .s_wvalid_i(w_valid), .s_wready_o(w_ready), .s_w_i(w_pl),
    .s_bvalid_o(b_valid), .s_bready_i(b_ready),
    .m_axi_arid, .m_axi_araddr, .m_axi_arlen, .m_axi_arsize, .m_axi_arburst, .m_axi_arlock,
    .m_axi_arcache, .m_axi_arprot, .m_axi_arvalid, .m_axi_arready,
    .m_axi_rvalid, .m_axi_rready, .m_axi_rlast,
    .m_axi_awid, .m_axi_awaddr, .m_axi_awlen, .m_axi_awsize, .m_axi_awburst, .m_axi_awlock,
    .m_axi_awcache, .m_axi_awprot, .m_axi_awvalid, .m_axi_awready,
    .m_axi_wdata, .m_axi_wstrb, .m_axi_wlast, .m_axi_wvalid, .m_axi_wready,
    .m_axi_bvalid, .m_axi_bready
  );

endmodule
