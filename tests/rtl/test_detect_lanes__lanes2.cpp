// eslam_detect_lanes at two pixels a clock (Lanes 2): the same tests as
// test_detect_lanes.cpp.
// verilator-params: -GLanes=2
#include "tests/rtl/test_detect_lanes.cpp"
