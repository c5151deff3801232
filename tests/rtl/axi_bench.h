// What the tests of the AXI masters (test_axi_read_master.cpp,
// test_axi_write_master.cpp) share: the bus settings they sweep, the bench of
// a verilated master on one AxiMem (sim/axi_mem.h), and the check of a
// protocol failure the memory model reports.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/axi_mem.h"
#include "sim/sim_ctrl.h"
#include "support/images.h"

namespace eslam::test {

// One bus setting: the latency of the direction under test, the stall rate of
// every channel, and the seed of the memory model and of the stream side.
struct AxiSetting {
  unsigned latency;
  double stall;
  uint32_t seed;

  // The memory's configuration, `latency` in `latency_of`
  // (&AxiMemConfig::read_latency or &AxiMemConfig::write_latency).
  sim::AxiMemConfig config(unsigned sim::AxiMemConfig::*latency_of) const {
    sim::AxiMemConfig cfg;
    cfg.*latency_of = latency;
    cfg.stalls = sim::AxiStalls::all(stall);
    cfg.seed = seed;
    return cfg;
  }

  // "<latency_name> 20, stall 0.3, seed 2".
  std::string describe(const std::string& latency_name) const {
    std::ostringstream s;
    s << latency_name << " " << latency << ", stall " << stall << ", seed " << seed;
    return s.str();
  }
};

// Every combination of the values, the latency varying slowest, the seed fastest.
inline std::vector<AxiSetting> axi_settings(std::initializer_list<unsigned> latencies,
                                            std::initializer_list<double> stalls,
                                            std::initializer_list<uint32_t> seeds) {
  std::vector<AxiSetting> out;
  for (unsigned latency : latencies)
    for (double stall : stalls)
      for (uint32_t seed : seeds) out.push_back({latency, stall, seed});
  return out;
}

// The sweep of both masters' stream tests: latencies 1 / 20 / 200, stalls
// 0 / 30 / 70 %, seeds 1..3.
inline std::vector<AxiSetting> stream_settings() {
  return axi_settings({1u, 20u, 200u}, {0.0, 0.3, 0.7}, {1u, 2u, 3u});
}

// The sweep of both masters' error-response tests: latencies 1 / 20 / 200,
// stalls 0 / 50 %, seeds 1 and 2.
inline std::vector<AxiSetting> error_settings() {
  return axi_settings({1u, 20u, 200u}, {0.0, 0.5}, {1u, 2u});
}

// The sweep of a master test: for every setting a fresh Bench made from the
// setting's memory configuration (its latency in `latency_of`), the rate of
// the stream side (1 without stalls, else 1 - stall / 2) and the seed; on it
// every job back to back, traced and labelled with the setting (the latency
// called `latency_name`) and describe_job(job), each run and checked by
// run_job(bench, job, setting); after the last job, check_bench(bench). The
// sweep stops at the first fatal failure.
template <typename Bench, typename Job>
void sweep_jobs(const std::vector<AxiSetting>& settings, const std::string& latency_name,
                unsigned sim::AxiMemConfig::*latency_of, const std::vector<Job>& jobs,
                const std::function<std::string(const Job&)>& describe_job,
                const std::function<void(Bench&, const Job&, const AxiSetting&)>& run_job,
                const std::function<void(Bench&)>& check_bench) {
  for (const AxiSetting& s : settings) {
    const double p_stream = s.stall == 0.0 ? 1.0 : 1.0 - s.stall / 2;
    const std::string what = s.describe(latency_name);
    SCOPED_TRACE(what);
    auto bench = std::make_unique<Bench>(s.config(latency_of), p_stream, s.seed);
    for (const Job& j : jobs) {
      SCOPED_TRACE(describe_job(j));
      bench->label(what + ", " + describe_job(j));
      run_job(*bench, j, s);  // back to back, no reset between jobs
      if (::testing::Test::HasFatalFailure()) return;
    }
    check_bench(*bench);
  }
}

// A verilated master (Top: a FlatAxiMaster) and one memory region of `size`
// bytes at `base` holding random_bytes(size, seed). A bench derived from it
// binds the port of its direction, drives the stream side and resets.
template <typename Top>
class AxiMasterBench {
 public:
  // Named in every failure thrown from run_to_idle() (the case and its seed).
  void label(const std::string& text) { label_ = text; }
  Top& top() { return sim_.top(); }
  sim::AxiMem& mem() { return mem_; }
  sim::SimCtrl<Top>& sim() { return sim_; }

  // The job has ended (done_o), with error_o as `with_error`, and the memory
  // answered every burst it accepted.
  void expect_ended(bool with_error) {
    EXPECT_TRUE(sim_.top().done_o);
    EXPECT_EQ(sim_.top().error_o != 0, with_error) << "error_o";
    EXPECT_TRUE(mem_.idle()) << "bursts accepted and not answered";
  }

 protected:
  AxiMasterBench(const sim::AxiMemConfig& cfg, uint64_t base, uint64_t size, uint32_t seed)
      : mem_(cfg) {
    mem_.add_region(base, size);
    mem_.write(base, random_bytes(size, seed));
  }

  // Cycles until the job ends (busy_o low), at most max_cycles; a protocol
  // failure or a hang is rethrown with the label before its message.
  void run_to_idle(uint64_t max_cycles) {
    Top& t = sim_.top();
    try {
      sim_.run_until([&t] { return !t.busy_o; }, max_cycles);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(label_ + ": " + e.what());
    }
  }

  sim::SimCtrl<Top> sim_;
  sim::AxiMem mem_;
  std::string label_;
};

// Runs f, expecting a std::runtime_error whose message has every part.
template <typename F>
void expect_failure(F f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no protocol failure";
  } catch (const std::runtime_error& e) {
    for (const std::string& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

// One protocol rule of the memory model broken from C++ on a fresh Bench (a
// master of plain fields m, stepped by step()) made with `cfg`: start(m),
// `cycles` steps, change(m); the step after that must fail naming every part.
template <typename Bench, typename Master>
void expect_rule_broken(const sim::AxiMemConfig& cfg, const std::function<void(Master&)>& start,
                        int cycles, const std::function<void(Master&)>& change,
                        const std::vector<std::string>& parts) {
  Bench b(cfg);
  start(b.m);
  for (int i = 0; i < cycles; ++i) b.step();
  change(b.m);
  expect_failure([&] { b.step(); }, parts);
}

}  // namespace eslam::test
