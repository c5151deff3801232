#!/usr/bin/env bash
# Vendor-free resource estimate: Yosys synth_xilinx for 7-series on one top
# module, then LUT / FF / DSP48E1 / block RAM (36 Kb tiles) beside the paper's
# Table 1 (eSLAM on XC7Z045: 56,954 LUT, 67,809 FF, 111 DSP, 78 BRAM).
#   fpga/yosys/estimate.sh TOP [LIST]   (make synth-estimate; LIST defaults to
#                                        rtl/sources.f, the one source list)
# LIST holds one path a line relative to the repository root, '#' comments.
# ESLAM_SYNTH_PARAMS="Name=value ..." (make synth-estimate SYNTH_PARAMS=...)
# sets TOP's parameters, e.g. Lanes=2 for eslam_feature_pipeline.
# Yosys maps to generic 7-series cells without the vendor's optimisations, so
# the figures are an estimate, not a Vivado utilisation report.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
top=${1:?usage: fpga/yosys/estimate.sh TOP [LIST] (LIST defaults to rtl/sources.f)}
# shellcheck source=fpga/yosys/sources.sh
. "$root/fpga/yosys/sources.sh"
eslam_read_sources "$root" "${2:-}" || exit 1
files=("${eslam_files[@]}")
list=${2:-$root/rtl/sources.f}
out=${ESLAM_SYNTH_DIR:-build/synth}
mkdir -p "$out"
eslam_params "$top" || exit 1
log="$out/$eslam_tag.log"
echo "synth_xilinx -family xc7 -top $top ${ESLAM_SYNTH_PARAMS:+with $ESLAM_SYNTH_PARAMS }(${#files[@]} files from $list); log: $log"
eslam_yosys "$top" "$log" "read_verilog -sv ${files[*]}; $eslam_chparam synth_xilinx -family xc7 -top $top -flatten; \
tee -o $out/$eslam_tag.stat stat" || exit 1
stat="$out/$eslam_tag.stat"
count() { awk -v pat="$1" '$1 ~ pat && $2 ~ /^[0-9]+$/ {s += $2} END {print s + 0}' "$stat"; }
lut=$(count '^LUT[1-6]$')
ff=$(count '^FD[RSCP]E$')
dsp=$(count '^DSP48E1$')
b36=$(count '^RAMB36E1$')
b18=$(count '^RAMB18E1$')
lutram=$(count '^RAM(32|64|128|256)[MX0-9]*$')
srl=$(count '^SRL(16E|C32E)$')
# LUTs as memory, as Vivado's "Slice LUTs" counts them beside the logic: a
# RAM32M / RAM64M (the LUT RAM Yosys maps to) fills the four LUTs of a slice,
# a shift register one LUT.
ram4=$(count '^RAM(32M|64M|128X1D|256X1S)$')
ram2=$(count '^RAM(32X1D|64X1D|128X1S)$')
ram1=$(count '^RAM(32X1S|64X1S)$')
lutmem=$((4 * ram4 + 2 * ram2 + ram1 + srl))
luts=$((lut + lutmem))
bram=$(awk -v a="$b36" -v b="$b18" 'BEGIN {printf "%.1f", a + b / 2}')
printf '\n| %-22s | %10s | %10s | %6s | %14s |\n' "$eslam_tag" LUT FF DSP48E1 "BRAM (36 Kb)"
printf '|%s|%s|%s|%s|%s|\n' "------------------------" "------------" "------------" "--------" "----------------"
printf '| %-22s | %10s | %10s | %6s | %14s |\n' "yosys estimate" "$luts" "$ff" "$dsp" "$bram"
printf '| %-22s | %10s | %10s | %6s | %14s |\n' "paper, Table 1" 56954 67809 111 78
echo
echo "(LUT: $lut as logic + $lutmem as memory: $lutram LUT-RAM cells and $srl shift registers"
echo " (SRL16E, up to 16 flip-flops in one LUT); $b36 RAMB36E1 + $b18 RAMB18E1)"
