// eslam_harris_lanes at two pixels a clock (Lanes 2: each lane's own partial
// box sums): the same tests as test_harris_lanes.cpp.
// verilator-params: -GLanes=2
#include "tests/rtl/test_harris_lanes.cpp"
