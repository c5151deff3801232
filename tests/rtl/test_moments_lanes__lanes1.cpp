// eslam_moments_lanes at one pixel a clock (Lanes 1, the region a 31x31
// window: what eslam_orientation_moments computes): the same tests as
// test_moments_lanes.cpp.
// verilator-params: -GLanes=1
#include "tests/rtl/test_moments_lanes.cpp"
