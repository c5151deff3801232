// The names of a register access type in the generated files: the short name
// of the register comments ("RO", "RW", "W1C", "WO") and the enumerator of the
// generated C++ enum RegAccess ("kReadOnly"), which mirrors gen::Access.
#pragma once

#include "gen/tables_gen.h"

namespace eslam::gen {

struct AccessNames {
  const char* abbrev;      // "W1C"
  const char* enumerator;  // "kWriteOneToClear"
};

inline AccessNames access_names(Access a) {
  switch (a) {
    case Access::kReadOnly:
      return {"RO", "kReadOnly"};
    case Access::kReadWrite:
      return {"RW", "kReadWrite"};
    case Access::kWriteOneToClear:
      return {"W1C", "kWriteOneToClear"};
    case Access::kWritePulse:
      return {"WO", "kWritePulse"};
  }
  return {"?", "?"};
}

}  // namespace eslam::gen
