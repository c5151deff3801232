# rtl/sources.f: every design file of the eSLAM accelerator, in compile order,
# one path per line relative to the repository root; '#' starts a comment.
# The one list read by `make lint` (yosys), `make synth-estimate`
# (fpga/yosys/estimate.sh), the Vivado flow (fpga/vivado/common.tcl) and the
# verilated top (sim/CMakeLists.txt). tests/fpga/test_file_list.cpp checks
# that every rtl/*.sv and rtl/*.v is listed exactly once and the package comes
# first.
# A new RTL file must be added here.

# The generated package (sw/gen): constants, register map, AXI structs.
rtl/eslam_pkg.sv

# Shared building blocks.
rtl/eslam_ram_1r1w.sv
rtl/eslam_sync_fifo.sv
rtl/eslam_pipe_delay.sv
rtl/eslam_sum_tree.sv
rtl/eslam_raster_counter.sv
rtl/eslam_run_cycles.sv

# AXI4 masters (eslam_pkg::axi_req_t / axi_rsp_t ports) with their shared
# address channel, the join of a reader and a writer into one port, and the
# arbiter that shares the HP port (with one address-channel grant each for AR
# and AW).
rtl/eslam_axi_addr_chan.sv
rtl/eslam_axi_read_master.sv
rtl/eslam_axi_write_master.sv
rtl/eslam_axi_record_writer.sv
rtl/eslam_axi_rw_join.sv
rtl/eslam_axi_grant.sv
rtl/eslam_axi_arbiter.sv

# ORB Extractor: image resizer, feature pipeline stages (paper Fig. 4), heap.
rtl/eslam_level_sizes.sv
rtl/eslam_image_resizer.sv
rtl/eslam_row_packer.sv
rtl/eslam_wide_window_buffer.sv
rtl/eslam_detect_lanes.sv
rtl/eslam_image_smoother.sv
rtl/eslam_fast_detector.sv
rtl/eslam_harris_response.sv
rtl/eslam_harris_lanes.sv
rtl/eslam_nms.sv
rtl/eslam_nms_lanes.sv
rtl/eslam_moment_deltas.sv
rtl/eslam_moments_lanes.sv
rtl/eslam_orientation_bin.sv
rtl/eslam_brief_computing.sv
rtl/eslam_brief_rotator.sv
rtl/eslam_feature_pipeline.sv
rtl/eslam_heap.sv
rtl/eslam_orb_extractor.sv

# BRIEF Matcher (paper Fig. 6): the compute core, then the block with its caches and AXI.
rtl/eslam_level0_pos.sv
rtl/eslam_cell_index.sv
rtl/eslam_match_core.sv
rtl/eslam_brief_matcher.sv

# Register file (AXI4-Lite, GP port), the accelerator, and the top Vivado
# packages: plain Verilog, the AXI structs as flat m_axi_* / s_axi_* wires.
rtl/eslam_regfile.sv
rtl/eslam_core.sv
rtl/eslam_top.v
