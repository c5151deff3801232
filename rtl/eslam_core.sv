// eslam_core: the eSLAM accelerator as the ARM sees it (paper Fig. 3): the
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
// Latency:    a 640x480 frame takes about 771,000 / ExtractLanes cycles
//             to extract plus a few hundred (the levels one after another,
//             the records written as they are kept); matching
//             1024 x 1024 about 141,000 from memory, or 131,000 after the
//             extraction when following it (docs/performance.md).
// Throughput: one extraction and one matching run at a time (they may overlap
//             when the matcher reads its queries from memory); START while
//             busy is ignored and flagged.
// Stalls:     AXI stalls on either port only slow the runs.
// Ports:      the AXI4-Lite slave as eslam_pkg::axi_lite_req_t / axi_lite_rsp_t,
//             the AXI4 master as axi_req_t / axi_rsp_t; eslam_top (plain
//             Verilog, for Vivado's IP packager) spells them out as the flat
//             s_axi_* / m_axi_* wires.
module eslam_core #(
  parameter int ExtractLanes = 4   // pixels a clock through the extractor's level pipeline: 1, 2 or 4
) (
  input  logic                     clk_i,
  input  logic                     rst_ni,

  // AXI4-Lite slave: registers (GP port).
  input  eslam_pkg::axi_lite_req_t axi_lite_req_i,
  output eslam_pkg::axi_lite_rsp_t axi_lite_rsp_o,

  // AXI4 master: image, scratch and result buffers (HP port, 64-bit data).
  output eslam_pkg::axi_req_t      axi_req_o,
  input  eslam_pkg::axi_rsp_t      axi_rsp_i,

  output logic                     irq_o
);

  logic        start, busy, done;
  logic [31:0] image_base, scratch_base, scratch_size, result_base, result_size;
  logic [eslam_pkg::REG_IMAGE_STRIDE_BITS-1:0]  image_stride;
  logic [eslam_pkg::REG_IMAGE_WIDTH_BITS-1:0]   image_width;
  logic [eslam_pkg::REG_IMAGE_HEIGHT_BITS-1:0]  image_height;
  logic [7:0]  thresh_hi, thresh_lo;
  logic [eslam_pkg::REG_MAX_FEATURES_BITS-1:0]  max_features;
  logic [eslam_pkg::REG_ERROR_FLAGS_BITS-1:0] errors;
  logic [31:0] feature_count, cycles;

  logic        m_start, m_follow, m_busy, m_done;
  logic [31:0] map_base, query_base, m_result_base, m_result_size;
  logic [eslam_pkg::REG_MAP_STRIDE_BITS-1:0]   map_stride;
  logic [eslam_pkg::REG_MAP_COUNT_BITS-1:0]    map_count;
  logic [eslam_pkg::REG_QUERY_STRIDE_BITS-1:0] query_stride;
  logic [eslam_pkg::REG_QUERY_COUNT_BITS-1:0]  query_count;
  logic [eslam_pkg::REG_MATCH_ERROR_FLAGS_BITS-1:0] m_errors;
  logic [31:0] m_count, m_cycles;

  logic        desc_valid;
  logic [255:0] desc;
  logic [39:0]  desc_pos;
  logic [$clog2(eslam_pkg::MAX_FEATURES)-1:0]   desc_slot;
  logic [$clog2(eslam_pkg::MAX_FEATURES+1)-1:0] desc_count;
  logic [eslam_pkg::REG_MATCH_GUIDE_BITS-1:0] m_guide;
  logic [31:0]  m_window;

  eslam_regfile u_regs (
    .clk_i, .rst_ni,
    .axi_lite_req_i, .axi_lite_rsp_o,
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
    .match_guide_o(m_guide), .match_window_o(m_window),
    .busy_i(busy), .done_pulse_i(done),
    .error_flags_i(done ? errors : '0),
    .feature_count_i(eslam_pkg::REG_FEATURE_COUNT_BITS'(feature_count)),
    .cycles_i(eslam_pkg::REG_CYCLES_BITS'(cycles)),
    .match_busy_i(m_busy), .match_done_pulse_i(m_done),
    .match_error_flags_i(m_done ? m_errors : '0),
    .match_count_i(eslam_pkg::REG_MATCH_COUNT_BITS'(m_count)),
    .match_cycles_i(eslam_pkg::REG_MATCH_CYCLES_BITS'(m_cycles)),
    .irq_o
  );

  // At most MAX_FEATURES records each: the counts fit their registers.
  logic unused_count;
  assign unused_count = ^{feature_count[31:eslam_pkg::REG_FEATURE_COUNT_BITS],
                          m_count[31:eslam_pkg::REG_MATCH_COUNT_BITS]};

  // The two masters' ports: 0 the extractor, 1 the matcher.
  eslam_pkg::axi_req_t ext_req, mat_req;
  eslam_pkg::axi_rsp_t ext_rsp, mat_rsp;

  eslam_orb_extractor #(.Lanes(ExtractLanes)) u_extractor (
    .clk_i, .rst_ni, .start_i(start),
    .image_base_i(image_base), .image_stride_i(32'(image_stride)),
    .image_width_i(12'(image_width)), .image_height_i(12'(image_height)),
    .scratch_base_i(scratch_base), .scratch_size_i(scratch_size),
    .result_base_i(result_base), .result_size_i(result_size),
    .thresh_hi_i(thresh_hi), .thresh_lo_i(thresh_lo), .max_features_i(12'(max_features)),
    .busy_o(busy), .done_o(done), .error_o(errors), .feature_count_o(feature_count),
    .cycles_o(cycles),
    .desc_valid_o(desc_valid), .desc_o(desc), .desc_pos_o(desc_pos),
    .desc_slot_o(desc_slot), .desc_count_o(desc_count),
    .axi_req_o(ext_req), .axi_rsp_i(ext_rsp)
  );

  // A wider extractor's line stores and survivor banks take block RAM that
  // the paper's Table 1 (78 BRAM36) does not leave: two of the matcher's
  // Descriptor Cache lanes are LUT RAM there (8 BRAM36 for about 1,900 LUT).
  localparam int MatchLutLanes = (ExtractLanes > 1) ? 2 : 0;

  eslam_brief_matcher #(.LutLanes(MatchLutLanes)) u_matcher (
    .clk_i, .rst_ni, .start_i(m_start), .follow_i(m_follow),
    .map_base_i(map_base), .map_stride_i(16'(map_stride)), .map_count_i(24'(map_count)),
    .query_base_i(query_base), .query_stride_i(16'(query_stride)),
    .query_count_i(12'(query_count)),
    .result_base_i(m_result_base), .result_size_i(m_result_size),
    .guide_i(m_guide), .window_i(m_window),
    .ext_desc_valid_i(desc_valid), .ext_desc_i(desc), .ext_pos_i(desc_pos),
    .ext_slot_i(desc_slot), .ext_count_i(desc_count), .ext_done_i(done),
    .ext_error_i(errors != '0),
    .busy_o(m_busy), .done_o(m_done), .error_o(m_errors), .match_count_o(m_count),
    .cycles_o(m_cycles),
    .axi_req_o(mat_req), .axi_rsp_i(mat_rsp)
  );

  eslam_axi_arbiter u_arbiter (
    .clk_i, .rst_ni,
    .slv0_req_i(ext_req), .slv0_rsp_o(ext_rsp), .slv1_req_i(mat_req), .slv1_rsp_o(mat_rsp),
    .mst_req_o(axi_req_o), .mst_rsp_i(axi_rsp_i)
  );

endmodule
