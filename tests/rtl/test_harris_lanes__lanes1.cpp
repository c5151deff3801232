// eslam_harris_lanes at one pixel a clock (Lanes 1, the region a 9x9 window:
// the level pipeline's Harris block): the same tests as test_harris_lanes.cpp.
// verilator-params: -GLanes=1
#include "tests/rtl/test_harris_lanes.cpp"
