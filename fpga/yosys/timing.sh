#!/usr/bin/env bash
# Vendor-free timing estimate: Yosys synth_xilinx for 7-series on one top
# module, then Yosys's static timing pass (sta) on the mapped netlist with the
# cell delays of Yosys's 7-series cell library (cells_sim.v read with
# -specify: LUT1..6, MUXF7/8, CARRY4, DSP48E1, RAMB18E1/36E1, SRL, flip-flop
# clock-to-Q, in ps; the asynchronous clear/preset arcs left out). It prints the longest register-to-register path in ns
# of cell delay with its start and end points, the cells on it by type, and
# the arrival histogram of every end point.
#   fpga/yosys/timing.sh TOP [LIST]   (make timing-estimate; LIST defaults to
#                                      rtl/sources.f, the one source list)
# TIMING_BAR_NS (default 5.0: half of the 10 ns clock, the other half left
# for routing) is the bar: a longer path exits with status 3 after the report.
# TIMING_STA_REPORT=FILE reads an earlier run's sta report (build/synth/TOP.sta)
# again instead of synthesising. ESLAM_SYNTH_PARAMS="Name=value ..." (make
# timing-estimate SYNTH_PARAMS=...) sets TOP's parameters, e.g. Lanes=2.
#
# What the estimate cannot see: routing (on a 7-series part often half a
# path's delay or more), flip-flop setup time and clock skew, fan-out (a
# cell's delay here does not grow with its load), Vivado's own optimisation
# (retiming, its DSP/BRAM register packing); module inputs count as arriving
# at time 0 (as from a register), so a block alone reports its internal paths
# only. `synth_xilinx -abc9` (timing-driven mapping) crashes Yosys 0.23 on the
# feature pipeline, so the mapping here is plain abc, which does not optimise
# for delay.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
top=${1:?usage: fpga/yosys/timing.sh TOP [LIST] (LIST defaults to rtl/sources.f)}
bar=${TIMING_BAR_NS:-5.0}
[[ $bar =~ ^[0-9]+(\.[0-9]+)?$ ]] || { echo "TIMING_BAR_NS must be a number of ns, not '$bar'" >&2; exit 1; }
out=${ESLAM_SYNTH_DIR:-build/synth}
mkdir -p "$out"
# shellcheck source=fpga/yosys/sources.sh
. "$root/fpga/yosys/sources.sh"
eslam_params "$top" || exit 1
log="$out/$eslam_tag.timing.log"
sta="$out/$eslam_tag.sta"
if [ -n "${TIMING_STA_REPORT:-}" ]; then
  # Only the report of an earlier run (sta's output, e.g. build/synth/TOP.sta) read again.
  [ -f "$TIMING_STA_REPORT" ] || { echo "TIMING_STA_REPORT $TIMING_STA_REPORT not found" >&2; exit 1; }
  sta=$TIMING_STA_REPORT
else
  eslam_read_sources "$root" "${2:-}" || exit 1
  # The cell library with its asynchronous clear/preset arcs (CLR/PRE -> Q)
  # dropped: a reset is not a data path (Vivado times it as recovery/removal),
  # and with them sta would start paths at rst_ni through every FDCE.
  cells="$(dirname "$(readlink -f "$(command -v yosys)")")/../share/yosys/xilinx/cells_sim.v"
  [ -f "$cells" ] || { echo "yosys's 7-series cell library not found at $cells" >&2; exit 1; }
  grep -v -E '\((pos|neg)edge (CLR|PRE) =>|\((CLR|PRE) => Q\)' "$cells" > "$out/cells_sim_no_reset_arcs.v"
  echo "synth_xilinx -family xc7 -top $top ${ESLAM_SYNTH_PARAMS:+with $ESLAM_SYNTH_PARAMS }then sta (${#eslam_files[@]} files from ${2:-rtl/sources.f}); log: $log"
  eslam_yosys "$top" "$log" "read_verilog -sv ${eslam_files[*]}; $eslam_chparam synth_xilinx -family xc7 -top $top -flatten; \
  read_verilog -lib -specify -overwrite $out/cells_sim_no_reset_arcs.v; tee -q -o $sta sta" || exit 1
fi
grep -q "^Latest arrival time" "$sta" || { echo "sta reported no path for $top (see $log)" >&2; exit 1; }

# sta lists the path from its end point back to the clock, two lines a cell:
#   "  ARRIVAL CELL (TYPE.FROM->TO)" then "    NET [BIT]", NET the cell's input.
# The start point is the first cell launched by a clock (C of a flip-flop,
# CLK of a DSP, SRL or BRAM); its output is the NET of the line before it.
awk -v root="$root/" -v top="$eslam_tag" -v bar="$bar" '
  # A cell or net name as the RTL reads: the root path dropped, and
  # "$mul$rtl/x.sv:90$1118" (an operator Yosys mapped) as "rtl/x.sv:90 ($mul)".
  function rtl(s,   m) {
    gsub(root, "", s); sub(/^\\/, "", s)
    if (match(s, /^\$[a-z_]+\$[^$]+\.s?v:[0-9.:-]+\$[0-9]+$/)) {
      m = substr(s, 2); op = substr(m, 1, index(m, "$") - 1); m = substr(m, index(m, "$") + 1)
      sub(/\$[0-9]+$/, "", m); s = m " ($" op ")"
    }
    return s
  }
  /^Latest arrival time/ { on = 1; next }
  /^Arrival histogram/ { on = 0; hist = 1 }
  on && /^ +[0-9]+ .*\(.*\)$/ {
    n++; t[n] = $1; cell[n] = $2; kind[n] = $NF; gsub(/[()]/, "", kind[n])
    if ($0 ~ /\(<primary input>\)$/) kind[n] = "module input"
    next
  }
  on && NF >= 1 && n > 0 && !(n in net) { net[n] = $0; sub(/^ +/, "", net[n]); next }
  hist { h = h $0 "\n" }
  END {
    if (n == 0) { print "no path in the sta report" > "/dev/stderr"; exit 1 }
    worst = t[1] / 1000.0
    for (i = 1; i <= n; i++) {
      split(kind[i], k, "."); type = k[1]; arc = k[2]
      # launched by a clock: C of a flip-flop, CLK of a DSP or SRL, the port clocks of a BRAM
      # (C of a DSP48E1 is a data input)
      if (s == 0 && ((type ~ /^FD/ && arc ~ /^C->/) || arc ~ /^(CLK|CLKARDCLK|CLKBWRCLK)->/)) s = i
      if (s == 0 && kind[i] == "module input") s = i
    }
    if (s == 0) s = n
    printf "\n| %-22s | %12s | %8s |\n", top, "worst path", "bar"
    printf "|------------------------|--------------|----------|\n"
    printf "| %-22s | %9.3f ns | %5.1f ns |\n", "yosys sta, cell delay", worst, bar
    printf "\nstart: %s (%s)\n", rtl(net[s - 1] != "" ? net[s - 1] : cell[s]), kind[s]
    printf "       launched by %s\n", rtl(cell[s])
    printf "end:   %s (%s)\n", rtl(net[1]), kind[1]
    printf "       into %s\n", rtl(cell[1])
    for (i = 2; i <= s; i++) if (kind[i] != "module input") { split(kind[i], k, "."); by[k[1]]++ }
    line = ""
    for (c in by) line = line sprintf("%s%d %s", line == "" ? "" : ", ", by[c], c)
    printf "cells on the path: %s\n", line
    printf "\nthe path, end point first (arrival in ps, cell, arc; then its input net):\n"
    for (i = 1; i <= s; i++) printf "  %6d  %s (%s)\n          %s\n", t[i], rtl(cell[i]), kind[i], rtl(net[i])
    printf "\nend points by arrival (ps):\n%s", h
    if (worst > bar + 0) {
      printf "\n%s: the worst path, %.3f ns of cell delay, is over the bar of %.1f ns\n", top, worst, bar
      exit 3
    }
    printf "\n%s: every path within %.1f ns of cell delay\n", top, bar
  }' "$sta"
