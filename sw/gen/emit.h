// Printers of the shared tables: the C++ header the golden model includes
// (sw/common/tables.h) and the SystemVerilog package the RTL uses
// (rtl/eslam_pkg.sv). Pure functions of the Tables; the text is the contract.
#pragma once

#include <string>

#include "gen/tables_gen.h"

namespace eslam::gen {

inline constexpr const char* kCppTablesPath = "sw/common/tables.h";
inline constexpr const char* kSvPackagePath = "rtl/eslam_pkg.sv";

std::string emit_cpp(const Tables& t);
std::string emit_sv(const Tables& t);

}  // namespace eslam::gen
