# common.tcl: what every step of the Vivado flow shares: the repository root,
# the top module, the one design source list (rtl/sources.f) and the register
# window read from the generated package. Sourced by build.tcl.

namespace eval eslam {
  # The repository root, two folders above this script.
  variable root [file normalize [file join [file dirname [info script]] .. ..]]
  # The accelerator's top module (the RTL top, checked by tests/fpga); the IP's name.
  variable top_module eslam_top
  # The one list of design files, compile order, package first.
  variable source_list [file join $root rtl sources.f]
  # The IP's identity in the catalogue (vendor:library:name:version).
  variable ip_vendor  eslam
  variable ip_library eslam
  variable ip_version 1.0
}

# Stops the flow with a message that says what to fix.
proc eslam::fail {msg} {
  puts "ERROR: \[eslam\] $msg"
  error "eslam: $msg"
}

# The design files of rtl/sources.f as absolute paths, in the listed order:
# '#' starts a comment, blank lines are skipped, paths are relative to the
# repository root. A listed file that does not exist stops the flow.
proc eslam::read_sources {} {
  variable root
  variable source_list
  if {![file exists $source_list]} {
    eslam::fail "source list $source_list not found"
  }
  set fh [open $source_list r]
  set text [read $fh]
  close $fh
  set files {}
  foreach line [split $text "\n"] {
    set hash [string first "#" $line]
    if {$hash >= 0} { set line [string range $line 0 [expr {$hash - 1}]] }
    set line [string trim $line]
    if {$line eq ""} { continue }
    set path [file join $root $line]
    if {![file exists $path]} {
      eslam::fail "rtl/sources.f names $line, which does not exist under $root"
    }
    lappend files $path
  }
  if {[llength $files] == 0} { eslam::fail "rtl/sources.f names no file" }
  if {[file tail [lindex $files 0]] ne "eslam_pkg.sv"} {
    eslam::fail "rtl/sources.f must list rtl/eslam_pkg.sv first (the package the others use)"
  }
  return $files
}

# eslam_pkg::REG_ADDR_BITS: the register window is 2**REG_ADDR_BITS bytes.
proc eslam::reg_addr_bits {} {
  variable root
  set fh [open [file join $root rtl eslam_pkg.sv] r]
  set text [read $fh]
  close $fh
  if {![regexp {localparam\s+int\s+REG_ADDR_BITS\s*=\s*([0-9]+)\s*;} $text -> bits]} {
    eslam::fail "REG_ADDR_BITS not found in rtl/eslam_pkg.sv; regenerate it with 'make gen'"
  }
  return $bits
}

# The newest version of a Xilinx catalogue IP, e.g. xilinx.com:ip:proc_sys_reset:5.0.
proc eslam::xilinx_ip {name} {
  set defs [lsort -dictionary [get_ipdefs -all "xilinx.com:ip:${name}:*"]]
  if {[llength $defs] == 0} {
    eslam::fail "IP xilinx.com:ip:$name not in the catalogue; is this a full Vivado installation?"
  }
  return [lindex $defs end]
}
