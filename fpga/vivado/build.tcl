# build.tcl: the eSLAM bitstream for a Zynq-7000 board, Vivado non-project
# mode (written for Vivado 2022.2 or later). `make bitstream` runs, in
# build/fpga (Vivado writes its log, journal and .Xil/ in the cwd),
#   vivado -mode batch -source <repository>/fpga/vivado/build.tcl -tclargs [options]
# (docs/fpga.md section 2 has the same call by hand).
# Options (each also from the environment; a -tclarg wins):
#   -part P      ESLAM_FPGA_PART   default xc7z045ffg900-2 (ZC706)
#   -board B     ESLAM_FPGA_BOARD  a board part (vendor:board:part0:rev), a
#                                  short name looked up in the installed board
#                                  files (zc706, pynq-z2, zedboard), or none;
#                                  default zc706 for the default part, else none
#   -out DIR     ESLAM_FPGA_OUT    default build/fpga of the repository (a
#                                  relative DIR is relative to the cwd)
#   -reg_base A  ESLAM_REG_BASE    default 0x43C00000 (docs/fpga.md, the overlay)
#   -jobs N      ESLAM_FPGA_JOBS   default 1 (threads for place and route)
#   -extract_lanes L  ESLAM_EXTRACT_LANES  default 4: pixels a clock through the
#                                  ORB Extractor (1, 2 or 4; eslam_top's
#                                  EXTRACT_LANES). 4 leaves no room on a
#                                  Zynq-7020 (99.8 % of its LUTs by Yosys's
#                                  count): take 1 or 2 there (docs/fpga.md, 4)
# Outputs in DIR: eslam.bit, eslam.bin (for the Linux FPGA manager), eslam.hwh
# (same base name as the .bit, as PYNQ wants), eslam.xsa, reports/*.rpt,
# checkpoints/*.dcp; ip_repo/ holds the packaged IP.
# Steps: package the IP (package_ip.tcl), block design (block_design.tcl),
# synth_design, opt/place/phys_opt/route, reports, timing check, bitstream,
# hardware export.

set script_dir [file dirname [file normalize [info script]]]
source [file join $script_dir common.tcl]
source [file join $script_dir package_ip.tcl]
source [file join $script_dir block_design.tcl]

# --- options ---------------------------------------------------------------
set known {-part -board -out -reg_base -jobs -extract_lanes}
for {set i 0} {$i < [llength $argv]} {incr i 2} {
  if {[lsearch -exact $known [lindex $argv $i]] < 0} {
    eslam::fail "unknown option [lindex $argv $i]; known: $known"
  }
}
set default_part xc7z045ffg900-2
set part     [eslam::option part ESLAM_FPGA_PART $default_part]
set board    [eslam::option board ESLAM_FPGA_BOARD [expr {$part eq $default_part ? "zc706" : "none"}]]
set out      [file normalize [eslam::option out ESLAM_FPGA_OUT [file join $eslam::root build fpga]]]
set reg_base [eslam::option reg_base ESLAM_REG_BASE 0x43C00000]
set jobs     [eslam::option jobs ESLAM_FPGA_JOBS 1]
set lanes    [eslam::option extract_lanes ESLAM_EXTRACT_LANES 4]
if {[lsearch -exact {1 2 4} $lanes] < 0} {
  eslam::fail "-extract_lanes $lanes: the ORB Extractor takes 1, 2 or 4 pixels a clock"
}

if {[llength [get_parts -quiet $part]] == 0} {
  eslam::fail "part $part is not installed in this Vivado; add the Zynq-7000 devices (Help > Add Design Tools or Devices) or pass -part"
}
if {$board eq "none"} {
  set board ""
} elseif {[llength [split $board :]] < 3} {
  # A short name: the newest installed board part whose name contains it.
  set found [get_board_parts -quiet -latest_file_version "*:${board}:*"]
  if {[llength $found] == 0} {
    eslam::fail "no board files for '$board' in this Vivado; install them (Xilinx board store, or the vendor's board files on board.repoPaths) or pass -board none and set the PS7 DDR/MIO by hand"
  }
  set board [lindex $found end]
}
if {$board ne "" && [get_property PART_NAME [get_board_parts $board]] ne $part} {
  eslam::fail "board $board is for part [get_property PART_NAME [get_board_parts $board]], not $part"
}
set_param general.maxThreads $jobs
puts "INFO: \[eslam\] part $part, board [expr {$board eq {} ? {none (PS7 defaults)} : $board}], registers at $reg_base, $lanes pixels a clock, output $out"

file mkdir $out
set rpt [file join $out reports]
set dcp [file join $out checkpoints]
file mkdir $rpt $dcp

# --- IP ----------------------------------------------------------------------
set ip_dir [file join $out ip_repo eslam_top]
eslam::package_ip $part $ip_dir [file join $out ip_pkg]
set ip_vlnv "${eslam::ip_vendor}:${eslam::ip_library}:${eslam::top_module}:${eslam::ip_version}"

# --- block design ------------------------------------------------------------
create_project -in_memory -part $part
if {$board ne ""} { set_property board_part $board [current_project] }
set_property target_language Verilog [current_project]
set_property ip_repo_paths [file join $out ip_repo] [current_project]
update_ip_catalog
set bd_name eslam_bd
set bd_file [eslam::create_block_design [file join $out bd] $bd_name $ip_vlnv $board $reg_base $lanes]
# Global synthesis: the IPs are synthesised with the design by synth_design
# (non-project mode has no out-of-context runs to launch).
set_property synth_checkpoint_mode None $bd_file
generate_target all $bd_file
read_verilog [make_wrapper -files $bd_file -top]
read_xdc [glob [file join $eslam::root fpga constraints *.xdc]]

# --- synthesis and implementation ------------------------------------------------
set top ${bd_name}_wrapper
synth_design -top $top -part $part
write_checkpoint -force [file join $dcp post_synth.dcp]
report_utilization -file [file join $rpt post_synth_utilization.rpt]
opt_design
place_design
phys_opt_design
route_design
write_checkpoint -force [file join $dcp post_route.dcp]

report_utilization -file [file join $rpt utilization.rpt]
report_utilization -hierarchical -file [file join $rpt utilization_hierarchical.rpt]
report_timing_summary -max_paths 20 -report_unconstrained -file [file join $rpt timing_summary.rpt]
report_clock_utilization -file [file join $rpt clock_utilization.rpt]
report_drc -file [file join $rpt drc.rpt]
report_methodology -file [file join $rpt methodology.rpt]
report_power -file [file join $rpt power.rpt]

# Timing: setup and hold must be met at 100 MHz, else the bitstream is not
# written (the reports above say where it fails).
set setup [get_timing_paths -delay_type max -max_paths 1]
set hold  [get_timing_paths -delay_type min -max_paths 1]
set wns [expr {$setup eq "" ? 0 : [get_property SLACK $setup]}]
set whs [expr {$hold eq "" ? 0 : [get_property SLACK $hold]}]
puts "INFO: \[eslam\] WNS $wns ns, WHS $whs ns at FCLK_CLK0 = 100 MHz"
if {$wns < 0 || $whs < 0} {
  eslam::fail "timing not met (WNS $wns ns, WHS $whs ns); see [file join $rpt timing_summary.rpt]"
}

# --- bitstream and hardware export -------------------------------------------------
set bit [file join $out eslam.bit]
write_bitstream -force $bit
# The Linux FPGA manager (fpgautil, /lib/firmware) loads a byte-swapped .bin.
# -size (MiB) fits the part's full bitstream (eslam::cfgmem_size_mb,
# common.tcl): 16 for the ZC706's XC7Z045.
write_cfgmem -force -format BIN -interface SMAPx32 -disablebitswap \
  -size [eslam::cfgmem_size_mb $part] -loadbit "up 0x0 $bit" [file join $out eslam.bin]
# PYNQ and the device-tree generator read the hardware handoff.
set hwh [glob -nocomplain [file join $out bd $bd_name hw_handoff ${bd_name}.hwh]]
if {$hwh eq ""} { set hwh [glob -nocomplain [file join $out bd * hw_handoff *.hwh]] }
if {$hwh eq ""} { eslam::fail "no .hwh under [file join $out bd]; generate_target did not write the hardware handoff" }
file copy -force [lindex $hwh 0] [file join $out eslam.hwh]
write_hw_platform -fixed -include_bit -force -file [file join $out eslam.xsa]

puts "INFO: \[eslam\] done: $out/eslam.{bit,bin,hwh,xsa}, reports in $rpt"
