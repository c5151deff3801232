// eslam_match_core with Lanes = 16: the same tests as test_match_core.cpp.
// verilator-params: -GLanes=16
#define ESLAM_MATCHER_LANES 16
#include "tests/rtl/test_match_core.cpp"
