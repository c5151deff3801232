#include "sim/axi_mem.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace eslam::sim {

namespace {

constexpr unsigned kBeatBytes = 8;
constexpr unsigned kBeatSize = 3;  // AxSIZE for 8 bytes
constexpr unsigned kIncr = 1;      // AxBURST INCR
constexpr uint64_t kPage = 4096;
constexpr uint64_t kMaxUnwrittenWarnings = 8;

std::string hex(uint64_t v) {
  std::ostringstream s;
  s << "0x" << std::hex << v;
  return s.str();
}

}  // namespace

AxiMem::AxiMem(const AxiMemConfig& config) : config_(config), rng_(config.seed) {
  if (config_.read_latency < 1 || config_.write_latency < 1)
    throw std::runtime_error("AxiMem: read_latency and write_latency must be at least 1");
  if (config_.max_reads < 1 || config_.max_writes < 1 || config_.max_burst < 1 || config_.w_buffer < 1)
    throw std::runtime_error("AxiMem: max_reads, max_writes, max_burst and w_buffer must be at least 1");
  for (double p :
       {config_.stalls.ar, config_.stalls.r, config_.stalls.aw, config_.stalls.w, config_.stalls.b})
    if (!(p >= 0.0 && p <= 1.0)) throw std::runtime_error("AxiMem: stall probabilities must lie in [0, 1]");
}

void AxiMem::add_region(uint64_t base, uint64_t size) {
  if (size == 0) throw std::runtime_error("AxiMem: region at " + hex(base) + " has size 0");
  for (const Region& r : regions_)
    if (base < r.base + r.data.size() && r.base < base + size)
      throw std::runtime_error("AxiMem: region " + hex(base) + "+" + hex(size) + " overlaps region at " +
                               hex(r.base));
  regions_.push_back({base, std::vector<uint8_t>(size, 0), std::vector<uint8_t>(size, 0)});
}

AxiMem::Region* AxiMem::find(uint64_t addr, size_t n) {
  for (Region& r : regions_)
    if (addr >= r.base && addr + n <= r.base + r.data.size()) return &r;
  return nullptr;
}

const AxiMem::Region* AxiMem::find(uint64_t addr, size_t n) const {
  for (const Region& r : regions_)
    if (addr >= r.base && addr + n <= r.base + r.data.size()) return &r;
  return nullptr;
}

void AxiMem::write(uint64_t addr, const uint8_t* data, size_t n) {
  Region* r = find(addr, n);
  if (!r)
    throw std::runtime_error("AxiMem: host write of " + std::to_string(n) + " bytes at " + hex(addr) +
                             " is outside every region");
  for (size_t i = 0; i < n; ++i) {
    r->data[addr - r->base + i] = data[i];
    r->written[addr - r->base + i] = 1;
  }
}

void AxiMem::fill(uint64_t addr, size_t n, uint8_t value) {
  std::vector<uint8_t> v(n, value);
  write(addr, v);
}

std::vector<uint8_t> AxiMem::read(uint64_t addr, size_t n) const {
  const Region* r = find(addr, n);
  if (!r)
    throw std::runtime_error("AxiMem: host read of " + std::to_string(n) + " bytes at " + hex(addr) +
                             " is outside every region");
  const auto first = r->data.begin() + static_cast<std::ptrdiff_t>(addr - r->base);
  return std::vector<uint8_t>(first, first + static_cast<std::ptrdiff_t>(n));
}

uint8_t AxiMem::peek(uint64_t addr) const { return read(addr, 1)[0]; }

bool AxiMem::written(uint64_t addr) const {
  const Region* r = find(addr, 1);
  if (!r) throw std::runtime_error("AxiMem: address " + hex(addr) + " is outside every region");
  return r->written[addr - r->base] != 0;
}

void AxiMem::inject_error(uint64_t base, uint64_t size, AxiResp resp, AxiErrorOn on) {
  if (resp != AxiResp::kSlvErr && resp != AxiResp::kDecErr)
    throw std::runtime_error("AxiMem: inject_error takes SLVERR or DECERR");
  errors_.push_back({base, size, resp, on});
}

AxiResp AxiMem::error_at(uint64_t addr, size_t n, bool read) const {
  const AxiErrorOn skip = read ? AxiErrorOn::kWrites : AxiErrorOn::kReads;
  for (const ErrorRange& e : errors_)
    if (e.on != skip && addr < e.base + e.size && e.base < addr + n) return e.resp;
  return AxiResp::kOkay;
}

void AxiMem::connect(const AxiReadPort& port) {
  rd_ = port;
  has_rd_ = true;
  *rd_.ar.ready = 0;
  *rd_.rvalid = 0;
  *rd_.rid = 0;
  *rd_.rdata = 0;
  *rd_.rresp = 0;
  *rd_.rlast = 0;
}

void AxiMem::connect(const AxiWritePort& port) {
  wr_ = port;
  has_wr_ = true;
  *wr_.aw.ready = 0;
  *wr_.wready = 0;
  *wr_.bvalid = 0;
  *wr_.bid = 0;
  *wr_.bresp = 0;
}

bool AxiMem::idle() const { return reads_.empty() && writes_.empty() && wbeats_.empty() && bresps_.empty(); }

void AxiMem::reset() {
  reads_.clear();
  writes_.clear();
  wbeats_.clear();
  bresps_.clear();
  rvalid_ = false;
  bvalid_ = false;
  ar_hold_ = Hold{};
  aw_hold_ = Hold{};
  w_hold_ = Hold{};
  if (has_rd_) *rd_.rvalid = 0;
  if (has_wr_) *wr_.bvalid = 0;
}

void AxiMem::fail(const char* channel, const std::string& what) const {
  throw std::runtime_error("AxiMem: cycle " + std::to_string(cycle_) + ", " + channel + ": " + what);
}

void AxiMem::check_hold(Hold& h, const char* channel, bool valid, bool ready, const Payload& payload) const {
  if (h.pending) {
    if (!valid) fail(channel, "VALID dropped before READY");
    if (payload != h.payload) fail(channel, "payload changed while VALID waited for READY");
  }
  h.pending = valid && !ready;
  h.payload = payload;
}

void AxiMem::check_burst(const char* channel, bool read, uint64_t addr, unsigned len, unsigned size,
                         unsigned burst) const {
  const unsigned beats = len + 1;
  const std::string what = "burst at " + hex(addr) + " of " + std::to_string(beats) + " beats";
  if (burst != kIncr)
    fail(channel, what + ": AxBURST " + std::to_string(burst) + ", only INCR (1) is modelled");
  if (size != kBeatSize)
    fail(channel, what + ": AxSIZE " + std::to_string(size) + ", only 3 (8 bytes) is modelled");
  if (addr % kBeatBytes != 0) fail(channel, what + ": address not 8-byte aligned");
  if (beats > config_.max_burst)
    fail(channel, what + ": longer than " + std::to_string(config_.max_burst) + " beats");
  if (addr % kPage + uint64_t{beats} * kBeatBytes > kPage) fail(channel, what + ": crosses a 4 KiB boundary");
  for (unsigned i = 0; i < beats; ++i) {
    const uint64_t a = addr + uint64_t{i} * kBeatBytes;
    if (error_at(a, kBeatBytes, read) == AxiResp::kOkay && !find(a, kBeatBytes))
      fail(channel, what + ": address " + hex(a) + " is outside every region");
  }
}

bool AxiMem::take_address(const AxiAddressPort& port, Hold& hold, const char* channel, bool read,
                          Burst& burst) const {
  const bool valid = *port.valid != 0, ready = *port.ready != 0;
  check_hold(hold, channel, valid, ready, {*port.addr, *port.len, *port.size, *port.burst, *port.id});
  if (!valid || !ready) return false;
  check_burst(channel, read, *port.addr, *port.len, *port.size, *port.burst);
  burst = {*port.addr, unsigned{*port.len} + 1u, 0, 0, *port.id, AxiResp::kOkay};
  return true;
}

bool AxiMem::stall(double p) { return p > 0.0 && coin_(rng_) < p; }

void AxiMem::sample() {
  if (has_rd_) {
    Burst ar{};
    if (take_address(rd_.ar, ar_hold_, "AR", true, ar)) {
      ar.ready = cycle_ + config_.read_latency;
      reads_.push_back(ar);
      ++stats_.ar;
    }
    if (*rd_.rvalid && *rd_.rready) {
      Burst& b = reads_.front();
      if (++b.beat == b.beats) reads_.pop_front();
      rvalid_ = false;
      ++stats_.r_beats;
    }
  }
  if (has_wr_) {
    Burst aw{};
    if (take_address(wr_.aw, aw_hold_, "AW", false, aw)) {
      writes_.push_back(aw);
      ++stats_.aw;
    }
    const bool wvalid = *wr_.wvalid != 0, wready = *wr_.wready != 0;
    check_hold(w_hold_, "W", wvalid, wready, {*wr_.wdata, *wr_.wstrb, *wr_.wlast, 0, 0});
    if (wvalid && wready) {
      wbeats_.push_back({*wr_.wdata, *wr_.wstrb, *wr_.wlast != 0});
      ++stats_.w_beats;
    }
    if (*wr_.bvalid && *wr_.bready) {
      bresps_.pop_front();
      bvalid_ = false;
      ++stats_.b;
    }
    apply_w_beats();
  }
}

void AxiMem::apply_w_beats() {
  while (!writes_.empty() && !wbeats_.empty()) {
    Burst& b = writes_.front();
    const WBeat w = wbeats_.front();
    wbeats_.pop_front();
    const uint64_t addr = b.addr + uint64_t{b.beat} * kBeatBytes;
    const std::string where = "beat " + std::to_string(b.beat) + " of the " + std::to_string(b.beats) +
                              "-beat burst at " + hex(b.addr);
    const bool last = b.beat + 1 == b.beats;
    if (w.last != last) fail("W", std::string("WLAST ") + (w.last ? "high" : "low") + " on " + where);
    if (config_.full_strobes && w.strb != 0xff)
      fail("W", "WSTRB " + hex(w.strb) + " not all ones on " + where);
    const AxiResp err = error_at(addr, kBeatBytes, false);
    if (err != AxiResp::kOkay) {
      if (static_cast<uint8_t>(err) > static_cast<uint8_t>(b.resp)) b.resp = err;
    } else {
      Region* r = find(addr, kBeatBytes);
      for (unsigned i = 0; i < kBeatBytes; ++i) {
        if (!((w.strb >> i) & 1u)) continue;
        r->data[addr - r->base + i] = static_cast<uint8_t>(w.data >> (8 * i));
        r->written[addr - r->base + i] = 1;
      }
    }
    if (last) {
      bresps_.push_back({cycle_ + config_.write_latency, b.id, b.resp});
      if (b.resp != AxiResp::kOkay) ++stats_.write_errors;
      writes_.pop_front();
    } else {
      ++b.beat;
    }
  }
}

void AxiMem::drive() {
  const uint64_t next = cycle_ + 1;  // the cycle these outputs are for
  if (has_rd_) {
    if (!rvalid_) {
      *rd_.rvalid = 0;
      *rd_.rlast = 0;
      if (!reads_.empty() && next >= reads_.front().ready && !stall(config_.stalls.r)) {
        const Burst& b = reads_.front();
        const uint64_t addr = b.addr + uint64_t{b.beat} * kBeatBytes;
        const AxiResp err = error_at(addr, kBeatBytes, true);
        uint64_t data = 0;
        if (err == AxiResp::kOkay) {
          const Region* r = find(addr, kBeatBytes);
          for (unsigned i = 0; i < kBeatBytes; ++i) {
            const uint64_t off = addr - r->base + i;
            data |= uint64_t{r->data[off]} << (8 * i);
            if (!r->written[off]) {
              if (stats_.unwritten_reads < kMaxUnwrittenWarnings)
                std::fprintf(stderr, "AxiMem warning: cycle %llu, R: read of never-written byte %s\n",
                             static_cast<unsigned long long>(next), hex(addr + i).c_str());
              ++stats_.unwritten_reads;
            }
          }
        } else {
          ++stats_.read_errors;
        }
        *rd_.rvalid = 1;
        *rd_.rdata = data;
        *rd_.rresp = static_cast<uint8_t>(err);
        *rd_.rlast = b.beat + 1 == b.beats;
        *rd_.rid = b.id;
        rvalid_ = true;
      }
    }
    *rd_.ar.ready = reads_.size() < config_.max_reads && !stall(config_.stalls.ar);
  }
  if (has_wr_) {
    if (!bvalid_) {
      *wr_.bvalid = 0;
      if (!bresps_.empty() && next >= bresps_.front().ready && !stall(config_.stalls.b)) {
        *wr_.bvalid = 1;
        *wr_.bresp = static_cast<uint8_t>(bresps_.front().resp);
        *wr_.bid = bresps_.front().id;
        bvalid_ = true;
      }
    }
    *wr_.aw.ready = writes_.size() + bresps_.size() < config_.max_writes && !stall(config_.stalls.aw);
    *wr_.wready = wbeats_.size() < config_.w_buffer && !stall(config_.stalls.w);
  }
  ++cycle_;
}

}  // namespace eslam::sim
