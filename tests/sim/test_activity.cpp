// Switching activity (sim/activity.h, RtlAccelerator::activity_begin/end):
// the SAIF of a window of a small frame through the verilated eslam_top.
// Checks its structure (header, DURATION, the instance path of the block
// design, balanced parentheses), that it names real signals of eslam_top
// (clock, reset, AXI ports, registers of sub-instances), and the counting
// convention: TC(clk_i) = 2 x window cycles, T0 + T1 + TX = DURATION for
// every net, and a window A:B covers B - A cycles.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "feature/extractor.h"
#include "sim/activity.h"
#include "sim/rtl_accelerator.h"
#include "support/images.h"
#include "support/temp_dir.h"

namespace {

using eslam::GreyImage;
using eslam::sim::RtlAccelerator;
using eslam::sim::RtlOptions;
using eslam::test::block_noise_image;

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Net {
  uint64_t t0, t1, tx, tc;
};

// Every NET entry: its path (instance names joined by '/', backslashes
// dropped) -> times and toggles.
std::map<std::string, Net> parse_nets(const std::string& saif, uint64_t* duration) {
  std::map<std::string, Net> nets;
  std::smatch m;
  if (std::regex_search(saif, m, std::regex(R"(\(DURATION (\d+)\))"))) *duration = std::stoull(m[1]);
  std::vector<std::string> path;
  std::istringstream in(saif);
  const std::regex inst(R"(^\s*\(INSTANCE (\S+)\s*$)");
  const std::regex net(R"(^\s*\((\S+) \(T0 (\d+)\) \(T1 (\d+)\) \(TX (\d+)\) \(TC (\d+)\) \(IG 0\)\)\s*$)");
  int depth = 0;
  std::vector<int> inst_depth;
  for (std::string line; std::getline(in, line);) {
    if (std::regex_match(line, m, inst)) {
      path.push_back(std::regex_replace(m[1].str(), std::regex(R"(\\)"), ""));
      inst_depth.push_back(depth);
    } else if (std::regex_match(line, m, net)) {
      std::string p;
      for (const auto& s : path) p += s + "/";
      p += std::regex_replace(m[1].str(), std::regex(R"(\\)"), "");
      nets[p] = {std::stoull(m[2]), std::stoull(m[3]), std::stoull(m[4]), std::stoull(m[5])};
    }
    for (char c : line) {
      if (c == '(') ++depth;
      if (c == ')') {
        --depth;
        if (!inst_depth.empty() && depth == inst_depth.back()) {
          inst_depth.pop_back();
          path.pop_back();
        }
      }
    }
  }
  EXPECT_EQ(depth, 0) << "unbalanced parentheses";
  return nets;
}

struct Window {
  std::string saif;
  eslam::sim::SaifSummary summary;
  uint64_t covered = 0;
};

Window run_window(const eslam::test::TempDir& dir, uint64_t from, uint64_t to) {
  RtlOptions o;
  o.activity = true;
  o.stall = 0.1;
  RtlAccelerator acc(o);
  eslam::ExtractorConfig cfg;
  cfg.max_features = 200;
  const std::string fst = dir.file("w.fst"), saif = dir.file("w.saif");
  acc.activity_begin(fst, from, to);
  acc.session().extract(block_noise_image(128, 96, 3), cfg);
  Window w;
  w.covered = acc.activity_end();
  w.summary = eslam::sim::write_saif_from_fst(fst, saif);
  w.saif = slurp(saif);
  return w;
}

const std::string kTop = "eslam_sim/eslam_bd_i/eslam/inst/";

TEST(Activity, WholeFrameNamesTheDesignAndCountsEdges) {
  eslam::test::TempDir dir("activity");
  const Window w = run_window(dir, 0, UINT64_MAX);
  ASSERT_GT(w.covered, 1000u);
  EXPECT_EQ(w.summary.cycles, w.covered);
  EXPECT_NE(w.saif.find("(SAIFVERSION \"2.0\")"), std::string::npos);
  EXPECT_NE(w.saif.find("(DIRECTION \"backward\")"), std::string::npos);
  EXPECT_NE(w.saif.find("(TIMESCALE 1 ps)"), std::string::npos);
  uint64_t duration = 0;
  const auto nets = parse_nets(w.saif, &duration);
  EXPECT_EQ(duration, w.covered * 10000) << "10 ns a cycle in ps";
  EXPECT_EQ(nets.size(), w.summary.nets);
  ASSERT_TRUE(nets.count(kTop + "clk_i"));
  EXPECT_EQ(nets.at(kTop + "clk_i").tc, 2 * w.covered) << "a clock toggles twice a cycle";
  EXPECT_EQ(nets.at(kTop + "clk_i").t1, duration / 2);
  EXPECT_EQ(w.summary.clock_toggles, 2 * w.covered);
  // rst_ni stays high in the window; the AXI ports and registers inside move.
  ASSERT_TRUE(nets.count(kTop + "rst_ni"));
  EXPECT_EQ(nets.at(kTop + "rst_ni").t1, duration);
  uint64_t axi_ports = 0, axi_toggles = 0, inner = 0, inner_toggles = 0, max_tc = 0;
  for (const auto& [name, n] : nets) {
    EXPECT_EQ(n.t0 + n.t1 + n.tx, duration) << name;
    max_tc = std::max(max_tc, n.tc);
    const std::string local = name.substr(0, kTop.size()) == kTop ? name.substr(kTop.size()) : "";
    ASSERT_FALSE(local.empty()) << name << " is not under " << kTop;
    if (local.find('/') == std::string::npos && local.rfind("m_axi", 0) == 0) {
      ++axi_ports;
      axi_toggles += n.tc;
    }
    if (local.find("u_extractor/") != std::string::npos) {  // at any depth (a wrapper may sit between)
      ++inner;
      inner_toggles += n.tc;
    }
    EXPECT_EQ(name.find("unnamedblk"), std::string::npos) << name;
  }
  EXPECT_LE(max_tc, 2 * w.covered) << "no bit changes more often than the clock";
  EXPECT_GT(axi_ports, 64u) << "the AXI master's ports, bit by bit";
  EXPECT_GT(axi_toggles, 0u);
  EXPECT_GT(inner, 1000u) << "the extractor's registers";
  EXPECT_GT(inner_toggles, 0u);
}

TEST(Activity, WindowCoversItsCycles) {
  eslam::test::TempDir dir("activity_window");
  const Window w = run_window(dir, 500, 1700);
  EXPECT_EQ(w.covered, 1200u);
  EXPECT_EQ(w.summary.cycles, 1200u);
  uint64_t duration = 0;
  const auto nets = parse_nets(w.saif, &duration);
  EXPECT_EQ(duration, 1200u * 10000);
  ASSERT_TRUE(nets.count(kTop + "clk_i"));
  EXPECT_EQ(nets.at(kTop + "clk_i").tc, 2400u);
}

TEST(Activity, InstancePathIsConfigurable) {
  eslam::test::TempDir dir("activity_inst");
  RtlOptions o;
  o.activity = true;
  RtlAccelerator acc(o);
  acc.activity_begin(dir.file("a.fst"), 0, 100);
  acc.run_cycles(200);
  EXPECT_EQ(acc.activity_end(), 100u);
  eslam::sim::SaifOptions so;
  so.root = "tb";
  so.instance = "top_i/acc";
  write_saif_from_fst(dir.file("a.fst"), dir.file("a.saif"), so);
  uint64_t duration = 0;
  const auto nets = parse_nets(slurp(dir.file("a.saif")), &duration);
  ASSERT_TRUE(nets.count("tb/top_i/acc/clk_i"));
  EXPECT_EQ(nets.at("tb/top_i/acc/clk_i").tc, 200u);
}

TEST(Activity, NeedsTheOption) {
  RtlAccelerator acc(RtlOptions{});
  EXPECT_THROW(acc.activity_begin("/nonexistent/x.fst", 0, 10), std::logic_error);
  RtlOptions both;
  both.activity = true;
  both.trace_path = "/tmp/x.fst";
  EXPECT_THROW(RtlAccelerator{both}, std::runtime_error);
}

}  // namespace
