// eslam_wide_window_buffer at two pixels a clock (Size 9, Lanes 2): the same
// tests as test_wide_window_buffer.cpp.
// verilator-params: -GLanes=2
#define ESLAM_WWB_SIZE 9
#define ESLAM_WWB_LANES 2
#include "tests/rtl/test_wide_window_buffer.cpp"
