// eslam_nms_lanes at two keys a clock (Lanes 2): the same tests as
// test_nms_lanes.cpp.
// verilator-params: -GLanes=2
#include "tests/rtl/test_nms_lanes.cpp"
