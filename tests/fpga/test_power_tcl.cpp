// fpga/vivado/power.tcl without Vivado: tclsh sources it with stub Vivado
// commands that log their calls, on a fake activity file and checkpoint.
// Checks the command sequence (open_checkpoint, read_saif -strip_path with the
// root and -out_file, report_power -file in the output's reports/), the
// energy per frame it writes (power x frame cycles / clock), and that it
// stops with a message on a missing activity info or a wrong instance path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/shell.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using eslam::test::run_shell;

const fs::path kRoot = ESLAM_SOURCE_DIR;

bool have_tclsh() { return run_shell("command -v tclsh >/dev/null").status == 0; }

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Stubs of the Vivado commands power.tcl calls; each call is logged.
const char* kStubs = R"(
set ::log {}
proc open_checkpoint {f} { lappend ::log "open_checkpoint $f" }
proc current_design {} { return design_1 }
proc get_property {name obj} { if {$name eq "PART"} { return xc7z045ffg900-2 }; return "" }
proc get_cells {args} {
  lappend ::log "get_cells $args"
  if {[lsearch $args -hierarchical] >= 0} { return eslam_bd_i/eslam/inst }
  if {[lindex $args end] eq "eslam_bd_i/eslam/inst"} { return [lindex $args end] }
  return {}
}
proc read_saif {args} { lappend ::log "read_saif $args" }
proc report_power {args} {
  lappend ::log "report_power $args"
  if {[lsearch $args -return_string] >= 0} {
    return "| Total On-Chip Power (W)  | 1.936        |\n| Dynamic (W)  | 0.2 |\n"
  }
  set f [lindex $args [expr {[lsearch $args -file] + 1}]]
  set fh [open $f w]; puts $fh report; close $fh
}
)";

struct PowerRun {
  eslam::test::TempDir dir{"power_tcl"};
  std::string act = dir.file("f.saif");
  std::string dcp = dir.file("post_route.dcp");
  std::string out = dir.file("out");
  PowerRun(const std::string& instance = "eslam_bd_i/eslam/inst") {
    write(act, "(SAIFILE)\n");
    write(dcp, "dcp\n");
    write(act + ".info", "frame 2\nframe_cycles 678000\nclock_mhz 100\nstrip_path eslam_sim\ninstance " +
                             instance + "\n");
  }
  eslam::test::ScriptRun run() {
    const std::string script = dir.file("run.tcl");
    write(script, std::string(kStubs) + "set argv [list -activity " + act + " -checkpoint " + dcp +
                      " -out " + out + "]\nsource " + (kRoot / "fpga/vivado/power.tcl").string() +
                      "\nforeach l $::log { puts \"LOG: $l\" }\n");
    return run_shell("tclsh " + script + " 2>&1");
  }
};

TEST(PowerTcl, ReadsTheActivityAndWritesTheEnergy) {
  if (!have_tclsh()) GTEST_SKIP() << "tclsh not installed";
  PowerRun s;
  const auto r = s.run();
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string rpt = s.out + "/reports";
  const size_t open = r.out.find("LOG: open_checkpoint " + s.dcp);
  const size_t saif = r.out.find("LOG: read_saif -strip_path eslam_sim -out_file " + rpt +
                                 "/saif_unmatched.txt " + s.act);
  const size_t power = r.out.find("LOG: report_power -file " + rpt + "/power_activity.rpt");
  ASSERT_NE(open, std::string::npos) << r.out;
  ASSERT_NE(saif, std::string::npos) << r.out;
  ASSERT_NE(power, std::string::npos) << r.out;
  EXPECT_LT(open, saif);
  EXPECT_LT(saif, power) << "the activity is read before report_power";
  // 1.936 W x 678000 cycles / 100 MHz = 13.126 mJ.
  EXPECT_NE(r.out.find("1.936 W x 678000 cycles / 100 MHz = 13.126 mJ per frame"), std::string::npos)
      << r.out;
  EXPECT_NE(slurp(rpt + "/energy.txt").find("13.126 mJ per frame"), std::string::npos);
  EXPECT_TRUE(fs::exists(rpt + "/power_activity.rpt"));
}

TEST(PowerTcl, StopsOnAWrongInstance) {
  if (!have_tclsh()) GTEST_SKIP() << "tclsh not installed";
  PowerRun s("design_1_i/eslam_0/inst");
  const auto r = s.run();
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("no cell design_1_i/eslam_0/inst"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--activity-instance"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("LOG: read_saif"), std::string::npos);
}

TEST(PowerTcl, StopsWithoutTheInfoFile) {
  if (!have_tclsh()) GTEST_SKIP() << "tclsh not installed";
  PowerRun s;
  fs::remove(s.act + ".info");
  const auto r = s.run();
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find(".info not found"), std::string::npos) << r.out;
}

TEST(PowerTcl, MakePowerWithoutVivadoStopsAtOnce) {
  if (run_shell("command -v vivado >/dev/null").status == 0) GTEST_SKIP() << "vivado installed";
  const auto r = run_shell("make -s -C " + kRoot.string() + " power ACTIVITY=x.saif 2>&1");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("vivado not found on PATH"), std::string::npos) << r.out;
}

}  // namespace
