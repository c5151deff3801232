// AxiMem: a cycle-driven AXI4 slave memory for Verilator harnesses, 64-bit data,
// 32-bit addresses.
//
// Memory:    byte-addressed regions added with add_region(); any bus access
//            outside them fails the run (std::runtime_error naming the
//            address), unless the address lies in an error range. Host access
//            (write/fill/read/peek) never goes through the bus. Reads of bytes
//            never written (by the host or the bus) are counted and the first
//            few are reported on stderr.
// Bursts:    INCR, size 3 (8 bytes), 8-byte aligned, at most max_burst beats,
//            never crossing 4 KiB (each a failure otherwise). Reads and writes
//            are processed in order of acceptance (IDs are echoed, not used for
//            reordering); up to max_reads / max_writes bursts outstanding
//            (READY low while full). W beats may come before their AW (up to
//            w_buffer beats are held). The first R beat of a burst comes
//            read_latency cycles after its AR handshake at the earliest, BVALID
//            write_latency cycles after the WLAST handshake.
// Stalls:    each cycle, with the channel's probability and a seeded generator:
//            ARREADY, AWREADY, WREADY low; no new RVALID / BVALID (a gap). A
//            VALID the model raised holds until READY.
// Errors:    inject_error() makes every beat touching a range answer SLVERR or
//            DECERR: reads return zero data, writes are not applied, and the B
//            of a burst with such a beat carries the error. A range may fail
//            reads only or writes only (AxiErrorOn); the other direction then
//            works as if the range had no error (inside a region), so a buffer
//            that is written and read back can fail on the read alone.
// Checks:    a VALID dropped or a payload changed before READY, a burst that
//            crosses 4 KiB, is too long, not INCR, not size 3 or misaligned,
//            WLAST on the wrong beat, WSTRB not all ones (when full_strobes;
//            otherwise the strobes are applied) throw std::runtime_error
//            "AxiMem: cycle N, CH: ...".
// Timing:    sample() runs before the rising edge (the handshakes it sees
//            complete on that edge), drive() after it (the model's outputs for
//            the next cycle); attach() registers both with a SimCtrl.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

namespace eslam::sim {

enum class AxiResp : uint8_t { kOkay = 0, kExOkay = 1, kSlvErr = 2, kDecErr = 3 };

// Which bursts an injected error range fails.
enum class AxiErrorOn : uint8_t { kReadsAndWrites, kReads, kWrites };

// Pointers to a master's channels (Verilator port types: 1..8 bits uint8_t,
// 32 bits uint32_t, 64 bits uint64_t). The model writes the non-const ones.
//
// An address channel, AR or AW: the two carry the same signals.
struct AxiAddressPort {
  const uint8_t* id;
  const uint32_t* addr;
  const uint8_t* len;
  const uint8_t* size;
  const uint8_t* burst;
  const uint8_t* valid;
  uint8_t* ready;
};

struct AxiReadPort {
  AxiAddressPort ar;
  uint8_t* rid;
  uint64_t* rdata;
  uint8_t* rresp;
  uint8_t* rlast;
  uint8_t* rvalid;
  const uint8_t* rready;
};

struct AxiWritePort {
  AxiAddressPort aw;
  const uint64_t* wdata;
  const uint8_t* wstrb;
  const uint8_t* wlast;
  const uint8_t* wvalid;
  uint8_t* wready;
  uint8_t* bid;
  uint8_t* bresp;
  uint8_t* bvalid;
  const uint8_t* bready;
};

// Binds the m_axi_* members of a verilated top (or any struct with those names).
template <typename Top>
AxiReadPort axi_read_port(Top& t) {
  return {{&t.m_axi_arid, &t.m_axi_araddr, &t.m_axi_arlen, &t.m_axi_arsize, &t.m_axi_arburst,
           &t.m_axi_arvalid, &t.m_axi_arready},
          &t.m_axi_rid, &t.m_axi_rdata, &t.m_axi_rresp, &t.m_axi_rlast, &t.m_axi_rvalid,
          &t.m_axi_rready};
}

template <typename Top>
AxiWritePort axi_write_port(Top& t) {
  return {{&t.m_axi_awid, &t.m_axi_awaddr, &t.m_axi_awlen, &t.m_axi_awsize, &t.m_axi_awburst,
           &t.m_axi_awvalid, &t.m_axi_awready},
          &t.m_axi_wdata, &t.m_axi_wstrb, &t.m_axi_wlast, &t.m_axi_wvalid, &t.m_axi_wready,
          &t.m_axi_bid, &t.m_axi_bresp, &t.m_axi_bvalid, &t.m_axi_bready};
}

// Probability per cycle that a channel stalls.
struct AxiStalls {
  double ar = 0, r = 0, aw = 0, w = 0, b = 0;
  static AxiStalls all(double p) { return {p, p, p, p, p}; }
};

struct AxiMemConfig {
  unsigned read_latency = 1;   // AR handshake to the first R beat, cycles (>= 1)
  unsigned write_latency = 1;  // WLAST handshake to BVALID, cycles (>= 1)
  unsigned max_reads = 8;      // outstanding read bursts
  unsigned max_writes = 8;     // outstanding write bursts (AW taken, B not yet)
  unsigned max_burst = 16;     // beats (AXI3)
  unsigned w_buffer = 64;      // W beats held ahead of their AW
  bool full_strobes = true;    // WSTRB must be 0xff
  AxiStalls stalls;
  uint32_t seed = 1;
};

struct AxiMemStats {
  uint64_t ar = 0, aw = 0;  // bursts accepted
  uint64_t r_beats = 0, w_beats = 0;
  uint64_t b = 0;                // B responses delivered
  uint64_t read_errors = 0;      // R beats answered SLVERR/DECERR
  uint64_t write_errors = 0;     // B answered SLVERR/DECERR
  uint64_t unwritten_reads = 0;  // bytes read that were never written
};

class AxiMem {
 public:
  explicit AxiMem(const AxiMemConfig& config = {});

  // Memory, host side.
  void add_region(uint64_t base, uint64_t size);
  void write(uint64_t addr, const uint8_t* data, size_t n);
  void write(uint64_t addr, const std::vector<uint8_t>& data) { write(addr, data.data(), data.size()); }
  void fill(uint64_t addr, size_t n, uint8_t value);
  std::vector<uint8_t> read(uint64_t addr, size_t n) const;
  uint8_t peek(uint64_t addr) const;
  bool written(uint64_t addr) const;
  void inject_error(uint64_t base, uint64_t size, AxiResp resp,
                    AxiErrorOn on = AxiErrorOn::kReadsAndWrites);
  void clear_errors() { errors_.clear(); }
  // Restarts the stall generator from `seed` (as if constructed with it): a
  // run of several frames can give each frame stalls of its own seed.
  void reseed(uint32_t seed) {
    rng_.seed(seed);
    coin_.reset();
  }

  // Ports: a model serves one read port and / or one write port.
  void connect(const AxiReadPort& port);
  void connect(const AxiWritePort& port);
  template <typename Sim>
  void attach(Sim& sim) {
    sim.on_sample([this] { sample(); });
    sim.on_drive([this] { drive(); });
  }
  void sample();  // before the rising edge
  void drive();   // after it

  const AxiMemStats& stats() const { return stats_; }
  const AxiMemConfig& config() const { return config_; }
  uint64_t cycle() const { return cycle_; }
  bool idle() const;  // nothing accepted and unanswered
  // A bus reset (the system's, with the master's): every accepted and
  // unanswered burst is dropped and VALIDs go low; memory contents stay (the
  // beats of a write burst already applied remain).
  void reset();

 private:
  struct Region {
    uint64_t base;
    std::vector<uint8_t> data;
    std::vector<uint8_t> written;
  };
  struct ErrorRange {
    uint64_t base, size;
    AxiResp resp;
    AxiErrorOn on;
  };
  struct Burst {
    uint64_t addr;
    unsigned beats;
    unsigned beat;
    uint64_t ready;  // first cycle its first R beat may be valid
    uint8_t id;
    AxiResp resp;  // writes: worst response of the beats so far
  };
  struct WBeat {
    uint64_t data;
    uint8_t strb;
    bool last;
  };
  struct BResp {
    uint64_t ready;
    uint8_t id;
    AxiResp resp;
  };
  using Payload = std::array<uint64_t, 5>;
  struct Hold {
    bool pending = false;
    Payload payload{};
  };

  [[noreturn]] void fail(const char* channel, const std::string& what) const;
  void check_hold(Hold& h, const char* channel, bool valid, bool ready, const Payload& payload) const;
  void check_burst(const char* channel, bool read, uint64_t addr, unsigned len, unsigned size,
                   unsigned burst) const;
  // The address channel `port` (AR when `read`) this cycle: checks that a
  // waiting payload held, and on a handshake checks the burst and returns
  // true with it in `burst` (no beat done, ready 0, resp OKAY).
  bool take_address(const AxiAddressPort& port, Hold& hold, const char* channel, bool read,
                    Burst& burst) const;
  Region* find(uint64_t addr, size_t n);
  const Region* find(uint64_t addr, size_t n) const;
  AxiResp error_at(uint64_t addr, size_t n, bool read) const;
  bool stall(double p);
  void apply_w_beats();

  AxiMemConfig config_;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> coin_{0.0, 1.0};
  std::vector<Region> regions_;
  std::vector<ErrorRange> errors_;
  AxiReadPort rd_{};
  AxiWritePort wr_{};
  bool has_rd_ = false, has_wr_ = false;
  uint64_t cycle_ = 0;
  AxiMemStats stats_;

  std::deque<Burst> reads_;
  bool rvalid_ = false;
  Hold ar_hold_;
  std::deque<Burst> writes_;  // AW taken, W beats not all applied
  std::deque<WBeat> wbeats_;  // W taken, not yet matched to an AW
  std::deque<BResp> bresps_;
  bool bvalid_ = false;
  Hold aw_hold_, w_hold_;
};

}  // namespace eslam::sim
