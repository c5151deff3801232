// FlatAxiMaster<Model>, FlatAxiLiteSlave<Model>: a verilated module whose AXI
// port is a packed struct of eslam_pkg (axi_req_o / axi_rsp_i of an AXI4
// master, axi_lite_req_i / axi_lite_rsp_o of an AXI4-Lite slave) with the flat
// Xilinx names of that port added beside its own ports: m_axi_* / s_axi_*, the
// names the Vivado-facing rtl/eslam_top.v gives them and the ones the bus
// models bind (sim/axi_mem.h axi_read_port / axi_write_port,
// sim/axi_lite_master.h). Use it as the Model of SimCtrl; every other port of
// the module is the model's own.
//
// Each eval() packs the flat inputs into the response (request) struct,
// evaluates the model, and unpacks the struct it drives into the flat
// outputs; SimCtrl and the bus models evaluate through it, so the flat names
// always show the settled values.
//
// Layout: the *_members() lists name the struct members in the declaration
// order of rtl/eslam_pkg.sv (highest first, the order of rtl/eslam_top.v's
// concatenations); a member out of place fails the module's AXI tests.
#pragma once

#include <verilated.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "common/tables.h"

namespace eslam::test {

// The bits of one packed struct as 32-bit words (bit 0 of word 0 the lowest),
// read and written member by member from the highest down.
class PackedBits {
 public:
  static constexpr unsigned kMaxBits = 256;

  explicit PackedBits(unsigned width) : width_(width), pos_(width) {
    if (width > kMaxBits) throw std::logic_error("flat_axi.h: struct wider than kMaxBits");
  }

  // From / to a verilated port: CData .. QData, or VlWide for 65 bits and more.
  template <typename Port>
  void load(const Port& port) {
    check_port(sizeof(Port));
    for (unsigned i = 0; i < words(); ++i) words_[i] = word_of(port, i);
  }
  template <typename Port>
  void store(Port& port) const {
    check_port(sizeof(Port));
    if constexpr (std::is_integral_v<Port>) {
      uint64_t v = 0;
      for (unsigned i = 0; i < words(); ++i) v |= uint64_t{words_[i]} << (32 * i);
      port = static_cast<Port>(v);
    } else {
      for (unsigned i = 0; i < words(); ++i) port[i] = words_[i];
    }
  }

  // The next member, `bits` wide (1..64), below the ones taken or put so far.
  uint64_t take(unsigned bits) {
    advance(bits);
    const unsigned w = pos_ / 32, o = pos_ % 32;
    uint64_t v = ((uint64_t{words_[w + 1]} << 32) | words_[w]) >> o;
    if (o != 0 && bits > 64 - o) v |= uint64_t{words_[w + 2]} << (64 - o);
    return v & mask(bits);
  }
  void put(unsigned bits, uint64_t value) {
    advance(bits);
    const unsigned w = pos_ / 32, o = pos_ % 32;
    const uint64_t v = value & mask(bits);
    words_[w] |= static_cast<uint32_t>(v << o);
    words_[w + 1] |= static_cast<uint32_t>(v >> (32 - o));
    if (o != 0) words_[w + 2] |= static_cast<uint32_t>(v >> (64 - o));
  }

  // Every bit taken or put.
  void done() const {
    if (pos_ != 0)
      throw std::logic_error("flat_axi.h: the members leave " + std::to_string(pos_) +
                             " low bits of the struct");
  }

 private:
  unsigned words() const { return (width_ + 31) / 32; }
  static uint64_t mask(unsigned n) { return n >= 64 ? ~uint64_t{0} : (uint64_t{1} << n) - 1; }
  template <typename Port>
  static uint32_t word_of(const Port& port, unsigned i) {
    if constexpr (std::is_integral_v<Port>)
      return static_cast<uint32_t>(static_cast<uint64_t>(port) >> (32 * i));
    else
      return port[i];
  }
  // Verilator's port type is the smallest that holds the struct.
  void check_port(size_t bytes) const {
    const size_t bits = 8 * bytes;
    const size_t low = bits <= 8 ? 0 : bits <= 64 ? bits / 2 : bits - 32;
    if (width_ > bits || width_ <= low)
      throw std::logic_error("flat_axi.h: a struct of " + std::to_string(width_) +
                             " bits does not fit a port of " + std::to_string(bits) +
                             " (eslam_pkg changed?)");
  }
  void advance(unsigned bits) {
    if (bits > 64 || bits > pos_) throw std::logic_error("flat_axi.h: members wider than the struct");
    pos_ -= bits;
  }

  unsigned width_, pos_;
  std::array<uint32_t, kMaxBits / 32 + 2> words_{};  // two spare words: a member spans three
};

namespace detail {

// Total width of a members() list.
template <typename List>
unsigned width_of(List&& members) {
  unsigned n = 0;
  members([&n](auto&, unsigned bits) { n += bits; });
  return n;
}

template <typename Port, typename List>
void pack(Port& port, List&& members) {
  PackedBits b(width_of(members));
  members([&b](auto& field, unsigned bits) { b.put(bits, static_cast<uint64_t>(field)); });
  b.done();
  b.store(port);
}

template <typename Port, typename List>
void unpack(const Port& port, List&& members) {
  PackedBits b(width_of(members));
  b.load(port);
  members([&b](auto& field, unsigned bits) {
    field = static_cast<std::remove_reference_t<decltype(field)>>(b.take(bits));
  });
  b.done();
}

}  // namespace detail

// An AXI4 master (eslam_pkg::axi_req_t axi_req_o, axi_rsp_t axi_rsp_i).
template <typename Model>
class FlatAxiMaster : public Model {
 public:
  using Model::Model;

  // Driven by the module (axi_req_o).
  uint8_t m_axi_awid = 0;
  uint32_t m_axi_awaddr = 0;
  uint8_t m_axi_awlen = 0, m_axi_awsize = 0, m_axi_awburst = 0, m_axi_awlock = 0;
  uint8_t m_axi_awcache = 0, m_axi_awprot = 0, m_axi_awvalid = 0;
  uint64_t m_axi_wdata = 0;
  uint8_t m_axi_wstrb = 0, m_axi_wlast = 0, m_axi_wvalid = 0, m_axi_bready = 0;
  uint8_t m_axi_arid = 0;
  uint32_t m_axi_araddr = 0;
  uint8_t m_axi_arlen = 0, m_axi_arsize = 0, m_axi_arburst = 0, m_axi_arlock = 0;
  uint8_t m_axi_arcache = 0, m_axi_arprot = 0, m_axi_arvalid = 0, m_axi_rready = 0;
  // Driven by the slave (axi_rsp_i).
  uint8_t m_axi_awready = 0, m_axi_arready = 0, m_axi_wready = 0;
  uint8_t m_axi_bvalid = 0, m_axi_bid = 0, m_axi_bresp = 0;
  uint8_t m_axi_rvalid = 0, m_axi_rid = 0;
  uint64_t m_axi_rdata = 0;
  uint8_t m_axi_rresp = 0, m_axi_rlast = 0;

  void eval() {
    detail::pack(this->axi_rsp_i, [this](auto&& f) { rsp_members(f); });
    Model::eval();
    detail::unpack(this->axi_req_o, [this](auto&& f) { req_members(f); });
  }

 private:
  static constexpr unsigned kId = 1, kAddr = 32, kData = 64;  // AXI_{ID,ADDR,DATA}_BITS

  // clang-format off: one line a channel.
  // axi_req_t {aw, aw_valid, w, w_valid, b_ready, ar, ar_valid, r_ready}.
  template <typename F>
  void req_members(F& f) {
    f(m_axi_awid, kId); f(m_axi_awaddr, kAddr); f(m_axi_awlen, 8); f(m_axi_awsize, 3);
    f(m_axi_awburst, 2); f(m_axi_awlock, 1); f(m_axi_awcache, 4); f(m_axi_awprot, 3);
    f(m_axi_awvalid, 1);
    f(m_axi_wdata, kData); f(m_axi_wstrb, kData / 8); f(m_axi_wlast, 1);
    f(m_axi_wvalid, 1);
    f(m_axi_bready, 1);
    f(m_axi_arid, kId); f(m_axi_araddr, kAddr); f(m_axi_arlen, 8); f(m_axi_arsize, 3);
    f(m_axi_arburst, 2); f(m_axi_arlock, 1); f(m_axi_arcache, 4); f(m_axi_arprot, 3);
    f(m_axi_arvalid, 1);
    f(m_axi_rready, 1);
  }
  // axi_rsp_t {aw_ready, ar_ready, w_ready, b_valid, b, r_valid, r}.
  template <typename F>
  void rsp_members(F& f) {
    f(m_axi_awready, 1); f(m_axi_arready, 1); f(m_axi_wready, 1);
    f(m_axi_bvalid, 1);
    f(m_axi_bid, kId); f(m_axi_bresp, 2);
    f(m_axi_rvalid, 1);
    f(m_axi_rid, kId); f(m_axi_rdata, kData); f(m_axi_rresp, 2); f(m_axi_rlast, 1);
  }
  // clang-format on
};

// An AXI4-Lite slave (eslam_pkg::axi_lite_req_t axi_lite_req_i,
// axi_lite_rsp_t axi_lite_rsp_o).
template <typename Model>
class FlatAxiLiteSlave : public Model {
 public:
  using Model::Model;

  // Driven by the master (axi_lite_req_i).
  uint16_t s_axi_awaddr = 0, s_axi_araddr = 0;
  uint8_t s_axi_awvalid = 0, s_axi_wstrb = 0, s_axi_wvalid = 0, s_axi_bready = 0;
  uint8_t s_axi_arvalid = 0, s_axi_rready = 0;
  uint32_t s_axi_wdata = 0;
  // Driven by the module (axi_lite_rsp_o).
  uint8_t s_axi_awready = 0, s_axi_wready = 0, s_axi_bresp = 0, s_axi_bvalid = 0;
  uint8_t s_axi_arready = 0, s_axi_rresp = 0, s_axi_rvalid = 0;
  uint32_t s_axi_rdata = 0;

  void eval() {
    detail::pack(this->axi_lite_req_i, [this](auto&& f) { req_members(f); });
    Model::eval();
    detail::unpack(this->axi_lite_rsp_o, [this](auto&& f) { rsp_members(f); });
  }

 private:
  static constexpr unsigned kAddr = tables::kRegAddrBits, kData = 32;  // AXI_LITE_DATA_BITS

  // clang-format off: one line a channel.
  // axi_lite_req_t {aw, aw_valid, w, w_valid, b_ready, ar, ar_valid, r_ready}.
  template <typename F>
  void req_members(F& f) {
    f(s_axi_awaddr, kAddr); f(s_axi_awvalid, 1);
    f(s_axi_wdata, kData); f(s_axi_wstrb, kData / 8); f(s_axi_wvalid, 1);
    f(s_axi_bready, 1);
    f(s_axi_araddr, kAddr); f(s_axi_arvalid, 1);
    f(s_axi_rready, 1);
  }
  // axi_lite_rsp_t {aw_ready, w_ready, b, b_valid, ar_ready, r, r_valid}.
  template <typename F>
  void rsp_members(F& f) {
    f(s_axi_awready, 1); f(s_axi_wready, 1);
    f(s_axi_bresp, 2); f(s_axi_bvalid, 1);
    f(s_axi_arready, 1);
    f(s_axi_rdata, kData); f(s_axi_rresp, 2); f(s_axi_rvalid, 1);
  }
  // clang-format on
};

}  // namespace eslam::test
