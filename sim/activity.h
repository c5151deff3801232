// Switching activity for Vivado's power analysis (UG907): a SAIF file written
// from a windowed FST of the verilated eslam_top (RtlAccelerator's
// activity_begin/activity_end dump every clock edge of the window, times in
// half clock cycles). `eslam sim --activity F.saif` writes it; `make power`
// (fpga/vivado/power.tcl) reads it with read_saif -strip_path.
//
// SAIF written (SAIF 2.0, backward):
//   (INSTANCE <root>  (INSTANCE <instance path, one level each>  ... the
//   eslam_top scope of the trace and its sub-scopes, each net bit by bit:
//   (NET (name (T0 d) (T1 d) (TX d) (TC n) (IG 0))) ...)))
// with TIMESCALE 1 ns and DURATION = window cycles x clock period; T0/T1/TX
// are the times the bit spent at 0, 1 and x/z, TC counts its 0<->1 changes
// (a clock toggles twice a cycle: TC(clk_i) = 2 x window cycles). Vector bits
// are name\[i\]; '[' ']' and '.' in scope names are escaped with '\'.
#pragma once

#include <cstdint>
#include <string>

namespace eslam::sim {

struct SaifOptions {
  std::string root = "eslam_sim";                   // the testbench level: read_saif -strip_path
  std::string instance = "eslam_bd_i/eslam/inst";  // eslam_top's cell in the implemented design
  std::string scope = "eslam_top";                  // the trace scope of the design top
  double clock_period_ns = 10.0;                    // 100 MHz
};

struct SaifSummary {
  uint64_t cycles = 0;       // window length in clock cycles
  uint64_t nets = 0;         // NET entries (bits) written
  uint64_t toggles = 0;      // sum of TC over them
  uint64_t clock_toggles = 0;  // TC of clk_i
};

// Reads the FST at fst_path (times in half clock cycles, as dumped by
// RtlAccelerator::activity_begin) and writes the SAIF of its `scope`
// subtree to saif_path. Throws std::runtime_error when the FST cannot be read,
// has no `scope`, or the SAIF cannot be written.
SaifSummary write_saif_from_fst(const std::string& fst_path, const std::string& saif_path,
                                const SaifOptions& options = {});

}  // namespace eslam::sim
