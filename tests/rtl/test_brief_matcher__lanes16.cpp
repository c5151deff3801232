// eslam_brief_matcher with Lanes = 16: the same tests as test_brief_matcher.cpp.
// verilator-params: -GLanes=16
#define ESLAM_MATCHER_LANES 16
#include "tests/rtl/test_brief_matcher.cpp"
