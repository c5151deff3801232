// fpga/devicetree/eslam-overlay.dtsi through dtc (Debian device-tree-compiler):
// it compiles as docs/fpga.md says with no warning, and applied (fdtoverlay)
// to a stand-in of the Xilinx Zynq-7000 tree (the labels it targets:
// fpga_full, amba, intc, clkc, as zynq-7000.dtsi names them) the merged tree
// passes dtc's checks too: simple_bus_reg only sees a node once it sits under
// the amba simple-bus. Then what the board needs of the merged tree: FCLK_CLK0
// claimed at the block design's rate, the register window and interrupt the
// driver uses, u-dma-buf at the root. Without dtc the tests skip, under CI
// (CI=true) they fail: device-tree-compiler is a setup package.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "common/tables.h"
#include "io/data_root.h"
#include "support/shell.h"

namespace {

namespace fs = std::filesystem;
namespace t = eslam::tables;
using eslam::test::run_shell;
using eslam::test::ScriptRun;

const fs::path kRoot = ESLAM_SOURCE_DIR;
const fs::path kOverlay = kRoot / "fpga/devicetree/eslam-overlay.dtsi";

// What the overlay needs of the base tree, shaped as Linux's
// arch/arm/boot/dts/xilinx/zynq-7000.dtsi: the amba bus is a simple-bus, the
// clock controller sits in the SLCR under it.
constexpr const char* kBaseTree = R"(/dts-v1/;
/ {
	#address-cells = <1>;
	#size-cells = <1>;
	compatible = "xlnx,zynq-7000";
	model = "stand-in for zynq-7000.dtsi";
	fpga_full: fpga-full {
		compatible = "fpga-region";
		#address-cells = <1>;
		#size-cells = <1>;
		ranges;
	};
	amba: axi {
		compatible = "simple-bus";
		#address-cells = <1>;
		#size-cells = <1>;
		interrupt-parent = <&intc>;
		ranges;
		intc: interrupt-controller@f8f01000 {
			compatible = "arm,cortex-a9-gic";
			#interrupt-cells = <3>;
			#address-cells = <0>;
			interrupt-controller;
			reg = <0xf8f01000 0x1000>, <0xf8f00100 0x100>;
		};
		slcr: slcr@f8000000 {
			compatible = "xlnx,zynq-slcr", "syscon", "simple-mfd";
			#address-cells = <1>;
			#size-cells = <1>;
			reg = <0xf8000000 0x1000>;
			ranges;
			clkc: clkc@100 {
				compatible = "xlnx,ps7-clkc";
				#clock-cells = <1>;
				reg = <0x100 0x100>;
			};
		};
	};
};
)";

// dtc's warnings beyond its defaults that apply to an overlay.
constexpr const char* kExtraWarnings =
    "-Wproperty_name_chars_strict -Wunique_unit_address_if_enabled";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

class Overlay : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* tool : {"dtc", "fdtoverlay", "fdtget"}) {
      if (run_shell(std::string("command -v ") + tool).status == 0) continue;
      if (eslam::running_under_ci())
        FAIL() << "CI: " << tool << " missing; `make setup` installs device-tree-compiler";
      GTEST_SKIP() << tool << " not found (apt-get install device-tree-compiler)";
    }
    dir_ = fs::temp_directory_path() / ("eslam_test_devicetree_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "base.dts") << kBaseTree;
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  std::string q(const fs::path& p) const { return "'" + p.string() + "'"; }

  // The overlay compiled as docs/fpga.md does, applied to the stand-in.
  void merge() {
    ScriptRun r = run_shell("dtc -@ -I dts -O dtb -o " + q(dir_ / "base.dtb") + " " +
                            q(dir_ / "base.dts"));
    ASSERT_EQ(r.status, 0) << r.out;
    ASSERT_EQ(r.out, "") << "the stand-in base tree itself warns";
    r = run_shell("dtc -@ -I dts -O dtb -o " + q(dir_ / "eslam.dtbo") + " " + q(kOverlay));
    ASSERT_EQ(r.status, 0) << r.out;
    r = run_shell("fdtoverlay -i " + q(dir_ / "base.dtb") + " -o " + q(dir_ / "merged.dtb") +
                  " " + q(dir_ / "eslam.dtbo"));
    ASSERT_EQ(r.status, 0) << "the overlay does not apply to the Zynq-7000 labels: " << r.out;
  }

  // fdtget of the merged tree (-t u: cells as decimal numbers).
  std::string get(const std::string& node, const std::string& prop, const char* type = "") {
    const ScriptRun r = run_shell(std::string("fdtget ") + type + " " + q(dir_ / "merged.dtb") +
                                  " '" + node + "' '" + prop + "'");
    EXPECT_EQ(r.status, 0) << node << " " << prop << ": " << r.out;
    return trim(r.out);
  }

  fs::path dir_;
};

TEST_F(Overlay, CompilesWithoutWarnings) {
  const ScriptRun r = run_shell(std::string("dtc -@ -I dts -O dtb ") + kExtraWarnings + " -o " +
                                q(dir_ / "eslam.dtbo") + " " + q(kOverlay));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "") << "dtc warns about " << kOverlay;
}

TEST_F(Overlay, AppliedToTheZynqTreeItPassesDtcsChecks) {
  merge();
  if (HasFatalFailure()) return;
  const ScriptRun r = run_shell("dtc -I dtb -O dtb -Wunique_unit_address_if_enabled -o " +
                                q(dir_ / "checked.dtb") + " " + q(dir_ / "merged.dtb"));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "") << "the tree with the overlay applied warns";
}

TEST_F(Overlay, ClaimsFclk0AtTheBlockDesignsRate) {
  merge();
  if (HasFatalFailure()) return;
  // The rate of FCLK_CLK0 in the block design, in Hz.
  std::smatch m;
  const std::string bd = slurp(kRoot / "fpga/vivado/block_design.tcl");
  ASSERT_TRUE(std::regex_search(bd, m, std::regex(R"(PCW_FPGA0_PERIPHERAL_FREQMHZ\s+\{?(\d+)\}?)")))
      << "no FCLK0 frequency in block_design.tcl";
  const std::string hz = std::to_string(std::stoul(m[1]) * 1000000ul);
  // Output 15 of the clock controller is fclk0 (zynq-7000.txt binding).
  const std::string clkc = get("/axi/slcr@f8000000/clkc@100", "phandle", "-t u");
  const std::string fclk0 = clkc + " 15";

  EXPECT_EQ(get("/eslam-fclk0", "compatible"), "xlnx,fclk");
  EXPECT_EQ(get("/eslam-fclk0", "clocks", "-t u"), fclk0);
  EXPECT_EQ(get("/eslam-fclk0", "assigned-clocks", "-t u"), fclk0);
  EXPECT_EQ(get("/eslam-fclk0", "assigned-clock-rates", "-t u"), hz);
  // The register node names its clock too, at the same rate.
  const std::string regs = "/axi/eslam@43c00000";
  EXPECT_EQ(get(regs, "clocks", "-t u"), fclk0);
  EXPECT_EQ(get(regs, "assigned-clocks", "-t u"), fclk0);
  EXPECT_EQ(get(regs, "assigned-clock-rates", "-t u"), hz);
}

TEST_F(Overlay, RegistersInterruptAndBufferAreWhereTheDriverLooks) {
  merge();
  if (HasFatalFailure()) return;
  const std::string regs = "/axi/eslam@43c00000";
  EXPECT_EQ(get(regs, "compatible"), "generic-uio");
  EXPECT_EQ(get(regs, "linux,uio-name"), "eslam");  // UioBusOptions::name
  EXPECT_EQ(get(regs, "reg", "-t u"),
            std::to_string(0x43C00000u) + " " + std::to_string(1u << t::kRegAddrBits));
  EXPECT_EQ(get(regs, "interrupts", "-t u"), "0 29 4");  // IRQ_F2P[0], level high
  // u-dma-buf at the root, not on the simple-bus.
  EXPECT_EQ(get("/udmabuf-eslam", "compatible"), "ikwzm,u-dma-buf");
  EXPECT_EQ(get("/udmabuf-eslam", "device-name"), "udmabuf0");  // BoardOptions::dma_device
  // Its size holds the board front end's layout: tests/driver/test_uio_bus.cpp.
  EXPECT_NE(get("/udmabuf-eslam", "size", "-t u"), "");
  EXPECT_EQ(get("/fpga-full", "firmware-name"), "eslam.bin");  // build.tcl's write_cfgmem
}

}  // namespace
