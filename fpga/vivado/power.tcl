# power.tcl: power and energy per frame of the routed design with the
# switching activity of a simulated frame (UG907). `make power` runs, in
# build/fpga,
#   vivado -mode batch -source <repository>/fpga/vivado/power.tcl -tclargs \
#     -activity F.saif [-checkpoint DCP] [-out DIR] [-part P]
# Options (each also from the environment; a -tclarg wins):
#   -activity F   ESLAM_ACTIVITY     the SAIF of `eslam sim --activity F`
#                                     (required), with F.info beside it (the
#                                     frame's cycles, the SAIF's root and the
#                                     instance path it was written for)
#   -checkpoint D ESLAM_FPGA_DCP     default DIR/checkpoints/post_route.dcp
#                                     (what `make bitstream` writes)
#   -out DIR      ESLAM_FPGA_OUT     default build/fpga of the repository
#   -part P       ESLAM_FPGA_PART    when given: the checkpoint must be for P
# Outputs in DIR/reports: power_activity.rpt (report_power with the activity),
# saif_unmatched.txt (read_saif -out_file: the SAIF nets that name no net of
# the design), energy.txt (power, cycles, energy per frame).
# Energy per frame = total on-chip power x frame cycles / clock (100 MHz).

set script_dir [file dirname [file normalize [info script]]]
source [file join $script_dir common.tcl]

# The F.info file of `eslam sim --activity F`: "key value" lines.
proc eslam::read_activity_info {path} {
  if {![file exists $path]} {
    eslam::fail "$path not found: write the activity with eslam sim --activity (it writes F.info beside F)"
  }
  set fh [open $path r]
  set text [read $fh]
  close $fh
  set info [dict create]
  foreach line [split $text "\n"] {
    set line [string trim $line]
    if {$line eq ""} { continue }
    dict set info [lindex $line 0] [lrange $line 1 end]
  }
  foreach key {frame_cycles clock_mhz strip_path instance} {
    if {![dict exists $info $key]} { eslam::fail "$path has no $key" }
  }
  return $info
}

# Total on-chip power in W from report_power's text.
proc eslam::total_power {report} {
  if {![regexp {Total On-Chip Power \(W\)\s*\|\s*([0-9.eE+-]+)} $report -> watts]} {
    eslam::fail "no 'Total On-Chip Power (W)' in the power report"
  }
  return $watts
}

# Energy in J of `cycles` cycles at `mhz` MHz and `watts` W.
proc eslam::frame_energy {watts cycles mhz} {
  return [expr {double($watts) * double($cycles) / (double($mhz) * 1e6)}]
}

set known {-activity -checkpoint -out -part}
for {set i 0} {$i < [llength $argv]} {incr i 2} {
  if {[lsearch -exact $known [lindex $argv $i]] < 0} {
    eslam::fail "unknown option [lindex $argv $i]; known: $known"
  }
}
set activity [eslam::option activity ESLAM_ACTIVITY ""]
if {$activity eq ""} { eslam::fail "-activity F.saif is required (eslam sim --activity F.saif)" }
set activity [file normalize $activity]
if {![file exists $activity]} { eslam::fail "activity file $activity not found" }
set out  [file normalize [eslam::option out ESLAM_FPGA_OUT [file join $eslam::root build fpga]]]
set dcp  [file normalize [eslam::option checkpoint ESLAM_FPGA_DCP [file join $out checkpoints post_route.dcp]]]
set part [eslam::option part ESLAM_FPGA_PART ""]
if {![file exists $dcp]} { eslam::fail "routed checkpoint $dcp not found: run make bitstream first" }
set info [eslam::read_activity_info "$activity.info"]
set rpt [file join $out reports]
file mkdir $rpt

open_checkpoint $dcp
if {$part ne "" && [get_property PART [current_design]] ne $part} {
  eslam::fail "checkpoint $dcp is for part [get_property PART [current_design]], not $part"
}
# The SAIF names eslam_top's nets under <strip_path>/<instance>/...; the
# instance must be a cell of this design (the block design's eslam cell).
set inst [dict get $info instance]
if {[llength [get_cells -quiet $inst]] == 0} {
  set found [get_cells -quiet -hierarchical -filter "ORIG_REF_NAME == $eslam::top_module || REF_NAME == $eslam::top_module"]
  eslam::fail "no cell $inst in the design (the activity's instance path); eslam_top is at: [expr {$found eq {} ? {not found} : $found}]; rewrite the activity with eslam sim --activity-instance PATH"
}
read_saif -strip_path [dict get $info strip_path] -out_file [file join $rpt saif_unmatched.txt] $activity
report_power -file [file join $rpt power_activity.rpt]
set watts [eslam::total_power [report_power -return_string]]
set cycles [dict get $info frame_cycles]
set mhz [dict get $info clock_mhz]
set joules [eslam::frame_energy $watts $cycles $mhz]
set line [format "frame %s: total on-chip power %.3f W x %s cycles / %s MHz = %.3f mJ per frame" \
  [expr {[dict exists $info frame] ? [dict get $info frame] : "?"}] $watts $cycles $mhz [expr {$joules * 1e3}]]
puts "INFO: \[eslam\] $line"
set fh [open [file join $rpt energy.txt] w]
puts $fh $line
puts $fh "activity $activity"
puts $fh "checkpoint $dcp"
puts $fh "report [file join $rpt power_activity.rpt]"
close $fh
