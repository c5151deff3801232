// AxiLiteMaster: drives the s_axi_* ports of a verilated AXI4-Lite slave (the
// register file, rtl/eslam_regfile.sv) through its SimCtrl, one transaction at
// a time. SimBus: the driver's Bus (sw/driver/bus.h) on top of it, so the
// driver programs the simulated device exactly as it will the board.
//
// Timing:   the master sets its inputs between ticks (a drive), settles the
//           model and looks at READY / VALID before each rising edge: a
//           handshake seen there completes on that edge, and the VALID (or
//           READY) drops right after it. VALID never waits for READY.
// Options:  a write presents AW and W together, or one of them first with
//           `gap` idle cycles before the other; BREADY / RREADY can come late
//           (ready_delay cycles after VALID) to test that the slave holds.
// Errors:   no handshake within timeout_cycles throws std::runtime_error
//           naming the channel and the address. SimBus throws on a response
//           other than OKAY, naming the offset.
//
// The model must have clk_i, rst_ni and s_axi_{aw,w,b,ar,r}* ports with the
// Xilinx names (awaddr awvalid awready wdata wstrb wvalid wready bresp bvalid
// bready araddr arvalid arready rdata rresp rvalid rready).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "driver/bus.h"
#include "sim/sim_ctrl.h"

namespace eslam::sim {

// AXI response codes (RRESP / BRESP).
enum class AxiLiteResp : uint8_t { kOkay = 0, kExOkay = 1, kSlvErr = 2, kDecErr = 3 };

// The name of a response, indexed by its code.
inline const char* to_string(AxiLiteResp r) {
  constexpr const char* kNames[] = {"OKAY", "EXOKAY", "SLVERR", "DECERR"};
  const auto code = static_cast<size_t>(r);
  return code < std::size(kNames) ? kNames[code] : "?";
}

enum class WriteOrder { kTogether, kAddressFirst, kDataFirst };

struct AxiLiteMasterConfig {
  uint64_t timeout_cycles = 1000;  // per handshake
  unsigned ready_delay = 0;        // cycles of BVALID / RVALID before BREADY / RREADY
  unsigned addr_bits = 12;         // the slave's address width; wider addresses throw
};

struct AxiLiteRead {
  uint32_t data;
  AxiLiteResp resp;
};

template <typename Model>
class AxiLiteMaster {
 public:
  explicit AxiLiteMaster(SimCtrl<Model>& sim, const AxiLiteMasterConfig& config = {})
      : sim_(sim), config_(config) {
    auto& m = sim_.top();
    m.s_axi_awvalid = 0;
    m.s_axi_wvalid = 0;
    m.s_axi_bready = 0;
    m.s_axi_arvalid = 0;
    m.s_axi_rready = 0;
  }

  AxiLiteMasterConfig& config() { return config_; }

  AxiLiteResp write(uint32_t addr, uint32_t data, uint8_t strb = 0xF,
                    WriteOrder order = WriteOrder::kTogether, unsigned gap = 0) {
    check_addr(addr);
    auto& m = sim_.top();
    m.s_axi_awaddr = static_cast<std::remove_reference_t<decltype(m.s_axi_awaddr)>>(addr);
    m.s_axi_wdata = data;
    m.s_axi_wstrb = static_cast<std::remove_reference_t<decltype(m.s_axi_wstrb)>>(strb & 0xF);
    if (order == WriteOrder::kTogether) {
      m.s_axi_awvalid = 1;
      m.s_axi_wvalid = 1;
      bool aw = false, w = false;
      uint64_t n = 0;
      while (!aw || !w) {
        m.eval();
        const bool aw_hs = m.s_axi_awvalid && m.s_axi_awready;
        const bool w_hs = m.s_axi_wvalid && m.s_axi_wready;
        sim_.tick();
        if (aw_hs) m.s_axi_awvalid = 0;
        if (w_hs) m.s_axi_wvalid = 0;
        aw = aw || aw_hs;
        w = w || w_hs;
        if (++n > config_.timeout_cycles && (!aw || !w)) fail(!aw ? "AW" : "W", addr);
      }
    } else {
      const bool aw_first = order == WriteOrder::kAddressFirst;
      handshake(aw_first ? m.s_axi_awvalid : m.s_axi_wvalid,
                aw_first ? m.s_axi_awready : m.s_axi_wready, aw_first ? "AW" : "W", addr);
      for (unsigned i = 0; i < gap; ++i) sim_.tick();
      handshake(aw_first ? m.s_axi_wvalid : m.s_axi_awvalid,
                aw_first ? m.s_axi_wready : m.s_axi_awready, aw_first ? "W" : "AW", addr);
    }
    AxiLiteResp resp = AxiLiteResp::kOkay;
    respond(m.s_axi_bvalid, m.s_axi_bready, "B", addr,
            [&] { resp = static_cast<AxiLiteResp>(m.s_axi_bresp & 3); });
    return resp;
  }

  AxiLiteRead read(uint32_t addr) {
    check_addr(addr);
    auto& m = sim_.top();
    m.s_axi_araddr = static_cast<std::remove_reference_t<decltype(m.s_axi_araddr)>>(addr);
    handshake(m.s_axi_arvalid, m.s_axi_arready, "AR", addr);
    AxiLiteRead r{0, AxiLiteResp::kOkay};
    respond(m.s_axi_rvalid, m.s_axi_rready, "R", addr, [&] {
      r.data = m.s_axi_rdata;
      r.resp = static_cast<AxiLiteResp>(m.s_axi_rresp & 3);
    });
    return r;
  }

 private:
  [[noreturn]] void fail(const char* channel, uint32_t addr) const {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "AxiLiteMaster: cycle %llu, %s of address 0x%03X: no handshake in %llu cycles",
                  static_cast<unsigned long long>(sim_.cycle()), channel, addr,
                  static_cast<unsigned long long>(config_.timeout_cycles));
    throw std::runtime_error(buf);
  }

  void check_addr(uint32_t addr) const {
    if (config_.addr_bits < 32 && (addr >> config_.addr_bits) != 0) {
      char buf[128];
      std::snprintf(buf, sizeof buf,
                    "AxiLiteMaster: address 0x%X is outside the %u-bit register window", addr,
                    config_.addr_bits);
      throw std::runtime_error(buf);
    }
  }

  // Raises valid until the edge on which ready is high, then drops it.
  template <typename V, typename R>
  void handshake(V& valid, const R& ready, const char* channel, uint32_t addr) {
    valid = 1;
    for (uint64_t n = 0;; ++n) {
      if (n >= config_.timeout_cycles) fail(channel, addr);
      sim_.top().eval();
      const bool done = ready != 0;
      sim_.tick();
      if (done) break;
    }
    valid = 0;
  }

  // Waits for the slave's valid, holds ready low for ready_delay cycles of it,
  // then takes the beat (capture() on the handshake edge).
  template <typename V, typename R>
  void respond(const V& valid, R& ready, const char* channel, uint32_t addr,
               const std::function<void()>& capture) {
    unsigned waited = 0;
    for (uint64_t n = 0;; ++n) {
      if (n >= config_.timeout_cycles) fail(channel, addr);
      ready = waited >= config_.ready_delay;
      sim_.top().eval();
      const bool done = valid && ready;
      if (valid) ++waited;
      if (done) capture();
      sim_.tick();
      if (done) break;
    }
    ready = 0;
  }

  SimCtrl<Model>& sim_;
  AxiLiteMasterConfig config_;
};

struct SimBusConfig {
  uint64_t poll_interval = 8;  // cycles between two polls in wait_until
};

// The driver's Bus on a verilated register file.
template <typename Model>
class SimBus final : public driver::Bus {
 public:
  explicit SimBus(SimCtrl<Model>& sim, const SimBusConfig& config = {},
                  const AxiLiteMasterConfig& master = {})
      : sim_(sim), master_(sim, master), config_(config) {}

  AxiLiteMaster<Model>& master() { return master_; }

  uint32_t read32(uint32_t offset) override {
    const AxiLiteRead r = master_.read(offset);
    if (r.resp != AxiLiteResp::kOkay) fail("read32", offset, r.resp);
    return r.data;
  }

  void write32(uint32_t offset, uint32_t value) override {
    const AxiLiteResp resp = master_.write(offset, value);
    if (resp != AxiLiteResp::kOkay) fail("write32", offset, resp);
  }

  // Polls done() every poll_interval cycles; the budget counts the cycles of
  // the polls (their bus traffic) too.
  bool wait_until(const std::function<bool()>& done, const driver::WaitBudget& budget) override {
    const uint64_t start = sim_.cycle();
    for (;;) {
      if (done()) return true;
      if (sim_.cycle() - start >= budget.cycles) return false;
      for (uint64_t i = 0; i < config_.poll_interval; ++i) sim_.tick();
    }
  }

 private:
  [[noreturn]] static void fail(const char* op, uint32_t offset, AxiLiteResp resp) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "SimBus: %s at offset 0x%03X answered %s", op, offset,
                  to_string(resp));
    throw std::runtime_error(buf);
  }

  SimCtrl<Model>& sim_;
  AxiLiteMaster<Model> master_;
  SimBusConfig config_;
};

}  // namespace eslam::sim
