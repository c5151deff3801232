// The accelerator's two AXI ports as packed structs, the way pulp-platform/axi
// declares them (include/axi/typedef.svh): one payload struct per channel, and
// per port a request (everything the master drives: payloads, VALIDs of AW, W
// and AR, READYs of B and R) and a response (everything the slave drives).
//   axi_req_t / axi_rsp_t            AXI4, the HP port: the masters of the ORB
//                                    Extractor and the BRIEF Matcher, the arbiter
//   axi_lite_req_t / axi_lite_rsp_t  AXI4-Lite, the GP port: the register file
// Every internal AXI port of rtl/ is one of these; only the Vivado-facing top
// (rtl/eslam_top.v) spells them out as the flat m_axi_* / s_axi_* wires, in the
// order of the members here.
#include <set>
#include <stdexcept>

#include "gen/tables_gen.h"

namespace eslam::gen {
namespace {

// Each type a struct uses is declared before it; no struct is empty.
void check(const std::vector<BusStruct>& structs) {
  std::set<std::string> declared;
  for (const BusStruct& s : structs) {
    if (s.members.empty()) throw std::logic_error("AXI struct " + s.name + " has no members");
    for (const BusMember& m : s.members) {
      if (!m.type.empty() && declared.count(m.type) == 0)
        throw std::logic_error("AXI struct " + s.name + "." + m.name + ": type " + m.type +
                               " is not declared before it");
      if (m.type.empty() == m.bits.empty())
        throw std::logic_error("AXI struct " + s.name + "." + m.name +
                               ": give either a type or a width");
    }
    if (!declared.insert(s.name).second)
      throw std::logic_error("AXI struct " + s.name + " declared twice");
  }
}

// A one-bit handshake, a payload field, a channel struct member.
BusMember bit(const char* name) { return {name, "", "1", ""}; }
BusMember field(const char* name, const char* bits, const char* doc) { return {name, "", bits, doc}; }
BusMember channel(const char* name, const std::string& type) { return {name, type, "", ""}; }

// A request (pulp's order, the same for AXI4 and AXI4-Lite): the master's
// payloads and VALIDs, and its READYs of B and R. `bus` is "axi" or "axi_lite".
std::vector<BusMember> request(const std::string& bus) {
  return {channel("aw", bus + "_aw_chan_t"), bit("aw_valid"), channel("w", bus + "_w_chan_t"),
          bit("w_valid"),                    bit("b_ready"),  channel("ar", bus + "_ar_chan_t"),
          bit("ar_valid"),                   bit("r_ready")};
}

}  // namespace

void add_axi_structs(Tables& t) {
  t.bus_widths = {
      {"AXI_ADDR_BITS", 32, "AXI4 master: address bits"},
      {"AXI_DATA_BITS", 64, "AXI4 master: data bits (S_AXI_HP0 at 64 bits)"},
      {"AXI_ID_BITS", 1, "AXI4 master: ID bits (every burst uses ID 0)"},
      {"AXI_LITE_DATA_BITS", 32, "AXI4-Lite slave: data bits; its address has REG_ADDR_BITS"},
  };

  // AW and AR carry the same fields (no QOS, REGION, ATOP or USER signals).
  const std::vector<BusMember> address = {
      field("id", "AXI_ID_BITS", "transaction ID"),
      field("addr", "AXI_ADDR_BITS", "byte address of the first beat"),
      field("len", "8", "beats - 1"),
      field("size", "3", "bytes per beat: 2^size"),
      field("burst", "2", "burst type: 1 INCR"),
      field("lock", "1", "exclusive access"),
      field("cache", "4", "memory attributes"),
      field("prot", "3", "protection attributes"),
  };
  const BusMember id = field("id", "AXI_ID_BITS", "");
  const BusMember resp = field("resp", "2", "0 OKAY, 1 EXOKAY, 2 SLVERR, 3 DECERR");
  const BusMember last = field("last", "1", "the last beat of the burst");
  const char* strobe = "byte i of data is written when bit i is set";
  const std::vector<BusMember> lite_address = {
      field("addr", "REG_ADDR_BITS", "byte offset in the register window")};
  t.bus_structs = {
      {"axi_aw_chan_t", "AXI4 write address channel (AW).", address},
      {"axi_w_chan_t",
       "AXI4 write data channel (W).",
       {field("data", "AXI_DATA_BITS", "little-endian"), field("strb", "AXI_DATA_BITS/8", strobe),
        last}},
      {"axi_b_chan_t", "AXI4 write response channel (B).", {id, resp}},
      {"axi_ar_chan_t", "AXI4 read address channel (AR).", address},
      {"axi_r_chan_t",
       "AXI4 read data channel (R).",
       {id, field("data", "AXI_DATA_BITS", "little-endian"), resp, last}},
      {"axi_req_t", "AXI4 request: what the master drives.", request("axi")},
      {"axi_rsp_t",
       "AXI4 response: what the slave drives.",
       {bit("aw_ready"), bit("ar_ready"), bit("w_ready"), bit("b_valid"),
        channel("b", "axi_b_chan_t"), bit("r_valid"), channel("r", "axi_r_chan_t")}},

      {"axi_lite_aw_chan_t", "AXI4-Lite write address channel (AW), no PROT.", lite_address},
      {"axi_lite_w_chan_t",
       "AXI4-Lite write data channel (W).",
       {field("data", "AXI_LITE_DATA_BITS", ""), field("strb", "AXI_LITE_DATA_BITS/8", strobe)}},
      {"axi_lite_b_chan_t", "AXI4-Lite write response channel (B).", {resp}},
      {"axi_lite_ar_chan_t", "AXI4-Lite read address channel (AR), no PROT.", lite_address},
      {"axi_lite_r_chan_t",
       "AXI4-Lite read data channel (R).",
       {field("data", "AXI_LITE_DATA_BITS", ""), resp}},
      {"axi_lite_req_t", "AXI4-Lite request: what the master drives.", request("axi_lite")},
      {"axi_lite_rsp_t",
       "AXI4-Lite response: what the slave drives.",
       {bit("aw_ready"), bit("w_ready"), channel("b", "axi_lite_b_chan_t"), bit("b_valid"),
        bit("ar_ready"), channel("r", "axi_lite_r_chan_t"), bit("r_valid")}},
  };
  check(t.bus_structs);
}

}  // namespace eslam::gen
