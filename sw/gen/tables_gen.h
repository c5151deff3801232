// The one source of truth for every constant the RTL and the software share:
// the RS-BRIEF and steered-BRIEF test patterns, the orientation thresholds,
// the smoothing weights, the fixed-point constants, the record layouts, the
// register map of the AXI4-Lite slave (rtl/eslam_regfile.sv, sw/driver/) and
// the AXI channel structs of the RTL's ports.
// generate_tables() computes them (deterministically, from fixed seeds);
// emit_cpp.h and emit_sv.h print them as sw/common/tables.h and rtl/eslam_pkg.sv.
// Both outputs are checked in; tests/gen/test_tables_fresh.cpp regenerates and compares.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace eslam::gen {

// One binary test: bit = I(p + s) > I(p + d) on the smoothed image.
struct Test {
  int sx, sy, dx, dy;
  bool operator==(const Test& o) const {
    return sx == o.sx && sy == o.sy && dx == o.dx && dy == o.dy;
  }
};

// A field of a little-endian record, listed from the lowest byte up.
struct Field {
  std::string name;
  int bits;         // width; every field is a whole number of bytes
  std::string doc;  // one line for the generated comment
};

// A member of a packed struct of the AXI ports (rtl/eslam_pkg.sv), in
// declaration order: the first member is the highest, as SystemVerilog packs.
// Either a channel struct declared before it (type), or a logic vector of
// `bits`: a number, or an expression of the package's constants.
struct BusMember {
  std::string name;
  std::string type;  // "axi_aw_chan_t"; empty for a logic vector
  std::string bits;  // "AXI_ADDR_BITS", "8"; "1" is one logic bit; empty with a type
  std::string doc;   // one line for the generated comment; may be empty
};

// One packed struct: a channel's payload, or a port's request or response.
struct BusStruct {
  std::string name;  // "axi_req_t"
  std::string doc;
  std::vector<BusMember> members;
};

// Register access types (rtl/eslam_regfile.sv).
enum class Access {
  kReadOnly,         // RO: reads the core's status or a constant; writes are ignored (OKAY)
  kReadWrite,        // RW: configuration; byte strobes apply, unimplemented bits read 0
  kWriteOneToClear,  // W1C: set by events, a written 1 clears the bit
  kWritePulse,       // WO: a written 1 pulses the core for one cycle; reads 0
};

// A named bit range of a register.
struct RegField {
  std::string name;  // "BUSY"
  int lsb;
  int bits;
  std::string doc;
};

// One 32-bit register: bits [bits-1:0] are implemented, the rest read 0.
struct Register {
  std::string name;  // "IMAGE_BASE"
  uint32_t offset;   // byte offset, a multiple of 4
  Access access;
  uint32_t reset;
  int bits;
  std::string doc;
  std::vector<RegField> fields;  // may be empty (the register is one value)
};

struct Tables {
  // Scalar constants, in the order they are emitted: {name, value, doc}.
  struct Constant {
    std::string name;
    int64_t value;
    std::string doc;
  };
  std::vector<Constant> constants;

  uint64_t rsbrief_seed = 0;
  std::vector<Test> rsbrief;                  // 256 tests, index 8k + j
  std::array<int32_t, 8> orient_tan_q12{};    // tan((i + 0.5) * 11.25 deg) * 4096
  std::array<int32_t, 7> gauss_weights{};     // 1-D smoothing kernel, sums to 256
  std::array<int32_t, 16> orient_half_width{};  // u(|dy|): largest u, u^2 + dy^2 <= 15^2

  uint64_t orb_seed = 0;
  std::vector<std::vector<Test>> orb;               // [30 bins][256 tests]
  std::vector<std::array<int32_t, 2>> orb_boundary_q14;  // [30] {cos, sin} * 16384

  std::vector<Field> feature_record;
  std::vector<Field> match_record;
  std::vector<Field> guided_entry;  // a map entry of the guided mode (docs/spec.md 9.1)

  int reg_addr_bits = 0;            // AXI4-Lite address width of the register file
  std::vector<Register> registers;  // in offset order

  // The AXI ports as packed structs (axi_gen.cpp): their widths, then the
  // channel, request and response structs, in declaration order.
  std::vector<Constant> bus_widths;
  std::vector<BusStruct> bus_structs;
};

Tables generate_tables();

// Fills t.reg_addr_bits and t.registers (regmap_gen.cpp). Reset values come
// from t.constants; throws std::logic_error when the map is inconsistent.
void add_register_map(Tables& t);

// Fills t.bus_widths and t.bus_structs (axi_gen.cpp); throws std::logic_error
// when a struct uses a type declared after it, or has no members.
void add_axi_structs(Tables& t);

// Deterministic 64-bit generator (SplitMix64) and its isotropic 2-D Gaussian
// draw (Box-Muller); exposed for tests.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next();
  double uniform();  // in (0, 1)
 private:
  uint64_t state_;
};

// Round half away from zero: the "symmetric" rounding of the spec.
int round_symmetric(double v);

}  // namespace eslam::gen
