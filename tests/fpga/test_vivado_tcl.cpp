// The Vivado flow without Vivado: what fpga/vivado/*.tcl must say, read from
// the scripts. package_ip.tcl declares the AXI bus parameters of s_axi and
// m_axi (PROTOCOL, widths, optional signals) instead of leaving them to the
// packager's inference, with the widths of the ports of rtl/eslam_top.v;
// build.tcl gives write_cfgmem the -size UG835 lists as required, and
// common.tcl's eslam::cfgmem_size_mb (run by tclsh when it is installed)
// sizes it to the part's full bitstream.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "support/shell.h"
#include "support/slurp.h"
#include "support/verilog_ports.h"

namespace {

namespace fs = std::filesystem;
using eslam::test::run_shell;
using eslam::test::ScriptRun;
using eslam::test::slurp;

const fs::path kRoot = ESLAM_SOURCE_DIR;

// Ports of rtl/eslam_top.v (the top Vivado packages, plain Verilog): name ->
// width in bits ("" when the range is not a number).
std::map<std::string, std::string> top_ports() {
  std::map<std::string, std::string> ports;
  for (const auto& [name, port] : eslam::test::verilog_ports(slurp(kRoot / "rtl/eslam_top.v")))
    ports[name] = eslam::test::literal_width(port.range);
  return ports;
}

// The eslam::set_bus_parameters call of package_ip.tcl on one interface
// variable (s_bi or m_bi): its key-value list, parameter -> value as written.
std::map<std::string, std::string> bus_parameters(const std::string& tcl, const std::string& bi) {
  std::map<std::string, std::string> params;
  const std::string call = "eslam::set_bus_parameters $" + bi + " [list";
  const size_t at = tcl.find(call);
  EXPECT_NE(at, std::string::npos) << "no `" << call << "` in package_ip.tcl";
  EXPECT_EQ(tcl.find(call, at + 1), std::string::npos) << bi << "'s parameters are set twice";
  if (at == std::string::npos) return params;
  const size_t end = tcl.find(']', at);
  std::istringstream list(tcl.substr(at + call.size(), end - at - call.size()));
  std::string key, value;
  while (list >> key) {
    if (key == "\\") continue;  // a line continuation
    list >> value;
    EXPECT_EQ(params.count(key), 0u) << bi << " sets " << key << " twice";
    params[key] = value;
  }
  return params;
}

// "1" when the port exists, else "0": the HAS_* parameters.
std::string has(const std::map<std::string, std::string>& ports, const std::string& name) {
  return ports.count(name) ? "1" : "0";
}

TEST(VivadoTcl, PackageIpDeclaresTheRegisterSlave) {
  const std::string tcl = slurp(kRoot / "fpga/vivado/package_ip.tcl");
  const auto ports = top_ports();
  ASSERT_TRUE(ports.count("s_axi_wdata")) << "no s_axi_wdata port in rtl/eslam_top.v";
  const auto p = bus_parameters(tcl, "s_bi");
  EXPECT_EQ(p.count("PROTOCOL") ? p.at("PROTOCOL") : "", "AXI4LITE");
  EXPECT_EQ(p.count("DATA_WIDTH") ? p.at("DATA_WIDTH") : "", ports.at("s_axi_wdata"));
  // The address is REG_ADDR_BITS wide, as the package says.
  EXPECT_EQ(p.count("ADDR_WIDTH") ? p.at("ADDR_WIDTH") : "", "$addr_bits");
  EXPECT_NE(tcl.find("set addr_bits [eslam::reg_addr_bits]"), std::string::npos);
  EXPECT_EQ(p.count("ID_WIDTH") ? p.at("ID_WIDTH") : "", has(ports, "s_axi_arid"));
  EXPECT_EQ(p.count("HAS_PROT") ? p.at("HAS_PROT") : "", has(ports, "s_axi_arprot"));
  EXPECT_EQ(p.count("HAS_WSTRB") ? p.at("HAS_WSTRB") : "", has(ports, "s_axi_wstrb"));
  EXPECT_EQ(p.count("HAS_BRESP") ? p.at("HAS_BRESP") : "", has(ports, "s_axi_bresp"));
  EXPECT_EQ(p.count("HAS_RRESP") ? p.at("HAS_RRESP") : "", has(ports, "s_axi_rresp"));
  EXPECT_EQ(p.count("READ_WRITE_MODE") ? p.at("READ_WRITE_MODE") : "", "READ_WRITE");
}

TEST(VivadoTcl, PackageIpDeclaresTheMemoryMaster) {
  const std::string tcl = slurp(kRoot / "fpga/vivado/package_ip.tcl");
  const auto ports = top_ports();
  for (const char* port : {"m_axi_wdata", "m_axi_araddr", "m_axi_awaddr", "m_axi_arid"})
    ASSERT_TRUE(ports.count(port)) << "no " << port << " port in rtl/eslam_top.v";
  const auto p = bus_parameters(tcl, "m_bi");
  const auto get = [&](const char* k) { return p.count(k) ? p.at(k) : std::string("(unset)"); };
  EXPECT_EQ(get("PROTOCOL"), "AXI4");
  EXPECT_EQ(get("DATA_WIDTH"), ports.at("m_axi_wdata"));
  EXPECT_EQ(get("DATA_WIDTH"), ports.at("m_axi_rdata"));
  EXPECT_EQ(get("ADDR_WIDTH"), ports.at("m_axi_araddr"));
  EXPECT_EQ(get("ADDR_WIDTH"), ports.at("m_axi_awaddr"));
  EXPECT_EQ(get("ID_WIDTH"), ports.at("m_axi_arid"));
  EXPECT_EQ(get("ID_WIDTH"), ports.at("m_axi_awid"));
  EXPECT_EQ(get("HAS_BURST"), has(ports, "m_axi_arburst"));
  EXPECT_EQ(get("HAS_LOCK"), has(ports, "m_axi_arlock"));
  EXPECT_EQ(get("HAS_CACHE"), has(ports, "m_axi_arcache"));
  EXPECT_EQ(get("HAS_PROT"), has(ports, "m_axi_arprot"));
  EXPECT_EQ(get("HAS_QOS"), has(ports, "m_axi_arqos"));
  EXPECT_EQ(get("HAS_REGION"), has(ports, "m_axi_arregion"));
  EXPECT_EQ(get("HAS_WSTRB"), has(ports, "m_axi_wstrb"));
  for (const char* user : {"AWUSER", "ARUSER", "WUSER", "RUSER", "BUSER"}) {
    std::string port = std::string("m_axi_") + user;
    for (auto& c : port) c = static_cast<char>(std::tolower(c));
    EXPECT_EQ(get((std::string(user) + "_WIDTH").c_str()), ports.count(port) ? ports.at(port) : "0")
        << user;
  }
  // Bursts of at most 16 beats (AXI3's limit, S_AXI_HP0), never narrow.
  EXPECT_EQ(get("MAX_BURST_LENGTH"), "16");
  EXPECT_EQ(get("SUPPORTS_NARROW_BURST"), "0");
}

TEST(VivadoTcl, BusParametersAreSetOnTheFoundInterfacesBeforeSaving) {
  const std::string tcl = slurp(kRoot / "fpga/vivado/package_ip.tcl");
  const size_t found = tcl.find("set m_bi [eslam::find_bus_interface $core master]");
  const size_t first = tcl.find("eslam::set_bus_parameters $s_bi");
  const size_t last = tcl.rfind("eslam::set_bus_parameters $m_bi");
  const size_t save = tcl.find("ipx::save_core $core");
  ASSERT_NE(found, std::string::npos);
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(save, std::string::npos);
  EXPECT_LT(found, first);
  EXPECT_LT(last, save);
}

// build.tcl's write_cfgmem call, continuation lines joined.
std::string write_cfgmem_call() {
  const std::string tcl = slurp(kRoot / "fpga/vivado/build.tcl");
  const size_t at = tcl.find("\nwrite_cfgmem ");
  EXPECT_NE(at, std::string::npos) << "build.tcl does not call write_cfgmem";
  if (at == std::string::npos) return "";
  std::string call;
  for (size_t i = at + 1; i < tcl.size(); ++i) {
    if (tcl[i] == '\\' && i + 1 < tcl.size() && tcl[i + 1] == '\n') {
      ++i;
      continue;
    }
    if (tcl[i] == '\n') break;
    call += tcl[i];
  }
  return call;
}

TEST(VivadoTcl, WriteCfgmemHasTheRequiredSize) {
  const std::string call = write_cfgmem_call();
  // UG835: write_cfgmem [-force] -format <arg> -size <arg> ...
  EXPECT_TRUE(std::regex_search(call, std::regex(R"(\s-size\s+\[eslam::cfgmem_size_mb \$part\])")))
      << call;
  EXPECT_TRUE(std::regex_search(call, std::regex(R"(\s-format\s+BIN\b)"))) << call;
  // The Zynq PCAP (the Linux FPGA manager) wants SMAPx32 without bit swap.
  EXPECT_TRUE(std::regex_search(call, std::regex(R"(\s-interface\s+SMAPx32\b)"))) << call;
  EXPECT_NE(call.find("-disablebitswap"), std::string::npos) << call;
  EXPECT_NE(call.find("eslam.bin"), std::string::npos) << call;
}

// eslam::cfgmem_size_mb PART through tclsh; "" (and the message in err) on failure.
std::string cfgmem_size(const std::string& part, std::string* err = nullptr) {
  // A script file: tclsh exits non-zero on an error in it (not when it reads stdin).
  const fs::path script =
      fs::temp_directory_path() / ("eslam_cfgmem_" + std::to_string(::getpid()) + ".tcl");
  std::ofstream(script) << "source {" << (kRoot / "fpga/vivado/common.tcl").string() << "}\n"
                        << "puts [eslam::cfgmem_size_mb " << part << "]\n";
  const ScriptRun r = run_shell("tclsh '" + script.string() + "'");
  fs::remove(script);
  if (err) *err = r.out;
  if (r.status != 0) return "";
  std::string out = r.out;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

TEST(VivadoTcl, CfgmemSizeHoldsThePartsFullBitstream) {
  if (run_shell("command -v tclsh").status != 0)
    GTEST_SKIP() << "tclsh not found (apt-get install tcl)";
  // Full bitstream lengths in bits (U-Boot include/zynqpl.h): the -size in
  // MiB is the smallest power of two that holds them.
  const struct {
    const char* part;
    uint64_t bits;
    const char* mib;
  } parts[] = {{"xc7z045ffg900-2", 106571232, "16"},  // ZC706, the default part
               {"xc7z020clg400-1", 32364512, "4"},    // PYNQ-Z2
               {"xc7z020clg484-1", 32364512, "4"},    // ZedBoard
               {"xc7z010clg400-1", 16669920, "2"},
               {"xc7z100ffg900-2", 139330784, "32"}};
  for (const auto& p : parts) {
    std::string err;
    const std::string mib = cfgmem_size(p.part, &err);
    EXPECT_EQ(mib, p.mib) << p.part << ": " << err;
    if (mib.empty()) continue;
    const uint64_t bytes = (p.bits + 7) / 8;
    const uint64_t size = std::stoull(mib) << 20;
    EXPECT_GE(size, bytes) << p.part << ": the bitstream does not fit";
    EXPECT_LT(size / 2, bytes) << p.part << ": not the smallest power of two";
  }
  // The default part of build.tcl has a size.
  std::smatch m;
  const std::string build = slurp(kRoot / "fpga/vivado/build.tcl");
  ASSERT_TRUE(std::regex_search(build, m, std::regex(R"(set default_part (\S+))")));
  EXPECT_EQ(cfgmem_size(m[1]), "16");
  // Another family is refused with a message, not a guess.
  std::string err;
  EXPECT_EQ(cfgmem_size("xc7a35ticsg324-1L", &err), "");
  EXPECT_NE(err.find("no bitstream length for part xc7a35ticsg324-1L"), std::string::npos) << err;
}

}  // namespace
