// eslam_moments_lanes at two pixels a clock (Lanes 2): the same tests as
// test_moments_lanes.cpp.
// verilator-params: -GLanes=2
#include "tests/rtl/test_moments_lanes.cpp"
