#include "sim/activity.h"

#include <cstdio>
#include <functional>
#include <ctime>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fstapi.h>

namespace eslam::sim {
namespace {

struct Var {
  std::string name;  // without a range suffix
  fstHandle handle = 0;
  uint32_t width = 1;
  int lsb = 0;  // index of the rightmost bit
};

struct Scope {
  std::string name;
  std::vector<std::unique_ptr<Scope>> children;
  std::vector<Var> vars;
};

// Per bit of a traced handle.
struct Bit {
  char value = 'x';
  uint64_t since = 0;
  uint64_t t0 = 0, t1 = 0, tx = 0, tc = 0;
  void settle(uint64_t now) {
    const uint64_t d = now - since;
    if (value == '0') t0 += d;
    else if (value == '1') t1 += d;
    else tx += d;
    since = now;
  }
};

struct State {
  std::vector<int64_t> offset;  // handle -> first Bit (bit 0 = rightmost), -1: not wanted
  std::vector<uint32_t> width;
  std::vector<Bit> bits;
  uint64_t start = 0;
};

void on_change(void* user, uint64_t time, fstHandle h, const unsigned char* value) {
  State& s = *static_cast<State*>(user);
  if (h >= s.offset.size() || s.offset[h] < 0 || value == nullptr) return;
  const uint32_t w = s.width[h];
  Bit* b = &s.bits[static_cast<size_t>(s.offset[h])];
  for (uint32_t k = 0; k < w; ++k) {
    char c = static_cast<char>(value[k]);
    if (c == '\0') break;
    if (c != '0' && c != '1') c = 'x';
    Bit& bit = b[w - 1 - k];
    if (c == bit.value) continue;
    bit.settle(time < s.start ? s.start : time);
    if ((bit.value == '0' && c == '1') || (bit.value == '1' && c == '0')) ++bit.tc;
    bit.value = c;
  }
}

// "name [7:0]" or "name[7:0]" (a packed range) -> name, width check, lsb.
using FstVar = decltype(fstHier::u.var);
Var parse_var(const FstVar& v) {
  Var out;
  out.handle = v.handle;
  out.width = v.length == 0 ? 1 : v.length;
  std::string name(v.name, v.name_length);
  const size_t sp = name.find(" [");
  if (sp != std::string::npos) {
    const std::string range = name.substr(sp + 2);
    name.resize(sp);
    int msb = 0, lsb = 0;
    if (std::sscanf(range.c_str(), "%d:%d]", &msb, &lsb) == 2 && msb >= lsb) out.lsb = lsb;
  }
  out.name = name;
  return out;
}

// A SAIF identifier: every character but [A-Za-z0-9_] escaped with '\'.
std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '_';
    if (!plain) out += '\\';
    out += c;
  }
  return out;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> out;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '/');)
    if (!part.empty()) out.push_back(part);
  return out;
}

struct Writer {
  std::ostream& out;
  const State& state;
  uint64_t unit;  // ps per half cycle
  SaifSummary& summary;

  void write_bit(const std::string& indent, const std::string& name, const Bit& b) {
    out << indent << "(" << name << " (T0 " << b.t0 * unit << ") (T1 " << b.t1 * unit << ") (TX "
        << b.tx * unit << ") (TC " << b.tc << ") (IG 0))\n";
    ++summary.nets;
    summary.toggles += b.tc;
  }

  void write_scope(const Scope& s, int depth, bool is_top) {
    const std::string in(static_cast<size_t>(2 * depth), ' ');
    if (!s.vars.empty()) {
      out << in << "(NET\n";
      for (const Var& v : s.vars) {
        const int64_t off = state.offset[v.handle];
        if (off < 0) continue;
        const Bit* b = &state.bits[static_cast<size_t>(off)];
        if (v.width == 1) {
          write_bit(in + "  ", escape(v.name), b[0]);
          if (is_top && v.name == "clk_i") summary.clock_toggles = b[0].tc;
        } else {
          for (uint32_t i = 0; i < v.width; ++i)
            write_bit(in + "  ", escape(v.name + "[" + std::to_string(v.lsb + static_cast<int>(i)) + "]"),
                      b[i]);
        }
      }
      out << in << ")\n";
    }
    for (const auto& c : s.children) {
      // Verilator's scopes of unnamed begin blocks hold procedural
      // temporaries (loop variables), no nets of the netlist.
      if (c->name.rfind("unnamedblk", 0) == 0) continue;
      out << in << "(INSTANCE " << escape(c->name) << "\n";
      write_scope(*c, depth + 1, false);
      out << in << ")\n";
    }
  }
};

}  // namespace

SaifSummary write_saif_from_fst(const std::string& fst_path, const std::string& saif_path,
                                const SaifOptions& options) {
  struct Closer {
    void operator()(void* ctx) const { fstReaderClose(ctx); }
  };
  std::unique_ptr<void, Closer> ctx(fstReaderOpen(fst_path.c_str()));
  if (!ctx) throw std::runtime_error("cannot read the activity trace " + fst_path);

  // The hierarchy; `top` is the first scope named options.scope.
  Scope root;
  std::vector<Scope*> stack{&root};
  Scope* top = nullptr;
  size_t top_depth = 0;
  while (fstHier* h = fstReaderIterateHier(ctx.get())) {
    if (h->htyp == FST_HT_SCOPE) {
      auto child = std::make_unique<Scope>();
      child->name.assign(h->u.scope.name, h->u.scope.name_length);
      Scope* raw = child.get();
      stack.back()->children.push_back(std::move(child));
      stack.push_back(raw);
      if (top == nullptr && raw->name == options.scope) {
        top = raw;
        top_depth = stack.size();
      }
    } else if (h->htyp == FST_HT_UPSCOPE) {
      if (stack.size() > 1) stack.pop_back();
    } else if (h->htyp == FST_HT_VAR) {
      if (top == nullptr || stack.size() < top_depth) continue;
      if (h->u.var.typ == FST_VT_VCD_REAL || h->u.var.typ == FST_VT_VCD_REAL_PARAMETER ||
          h->u.var.typ == FST_VT_VCD_PARAMETER || h->u.var.typ == FST_VT_GEN_STRING)
        continue;
      stack.back()->vars.push_back(parse_var(h->u.var));
    }
  }
  if (top == nullptr) throw std::runtime_error(fst_path + " has no scope " + options.scope);

  State state;
  const fstHandle max_handle = fstReaderGetMaxHandle(ctx.get());
  state.offset.assign(static_cast<size_t>(max_handle) + 1, -1);
  state.width.assign(static_cast<size_t>(max_handle) + 1, 0);
  fstReaderClrFacProcessMaskAll(ctx.get());
  size_t nbits = 0;
  const std::function<void(const Scope&)> collect = [&](const Scope& s) {
    for (const Var& v : s.vars) {
      if (v.handle == 0 || v.handle > max_handle || state.offset[v.handle] >= 0) continue;
      state.offset[v.handle] = static_cast<int64_t>(nbits);
      state.width[v.handle] = v.width;
      nbits += v.width;
      fstReaderSetFacProcessMask(ctx.get(), v.handle);
    }
    for (const auto& c : s.children) collect(*c);
  };
  collect(*top);
  state.start = fstReaderGetStartTime(ctx.get());
  const uint64_t end = fstReaderGetEndTime(ctx.get());
  state.bits.assign(nbits, Bit{'x', state.start, 0, 0, 0, 0});
  fstReaderIterBlocks(ctx.get(), on_change, &state, nullptr);
  for (Bit& b : state.bits) b.settle(end);

  SaifSummary summary;
  summary.cycles = (end - state.start) / 2;
  // Times in ps: a half cycle is clock_period_ns * 500 ps.
  const uint64_t unit = static_cast<uint64_t>(options.clock_period_ns * 500.0 + 0.5);

  std::ofstream out(saif_path);
  if (!out) throw std::runtime_error("cannot write the activity file " + saif_path);
  char date[64] = "";
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%a %b %d %H:%M:%S %Y", std::localtime(&now));
  out << "(SAIFILE\n(SAIFVERSION \"2.0\")\n(DIRECTION \"backward\")\n(DESIGN \"" << options.scope
      << "\")\n(DATE \"" << date << "\")\n(VENDOR \"eslam\")\n(PROGRAM_NAME \"eslam sim\")\n"
      << "(VERSION \"1.0\")\n(DIVIDER / )\n(TIMESCALE 1 ps)\n(DURATION " << (end - state.start) * unit
      << ")\n";
  // The root (stripped by read_saif -strip_path), then one INSTANCE per level
  // of the implemented design's path to eslam_top.
  std::vector<std::string> levels{options.root};
  for (const std::string& p : split_path(options.instance)) levels.push_back(p);
  int depth = 0;
  for (const std::string& l : levels) {
    out << std::string(static_cast<size_t>(2 * depth), ' ') << "(INSTANCE " << escape(l) << "\n";
    ++depth;
  }
  Writer w{out, state, unit, summary};
  w.write_scope(*top, depth, true);
  for (int d = depth - 1; d >= 0; --d) out << std::string(static_cast<size_t>(2 * d), ' ') << ")\n";
  out << ")\n";
  if (!out) throw std::runtime_error("error writing the activity file " + saif_path);
  return summary;
}

}  // namespace eslam::sim
