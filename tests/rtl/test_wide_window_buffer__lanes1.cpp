// eslam_wide_window_buffer at one pixel a clock (Size 9, Lanes 1: the 1-pixel
// pipeline's Image Cache, its beats the pixels): the same tests as
// test_wide_window_buffer.cpp.
// verilator-params: -GLanes=1
#define ESLAM_WWB_SIZE 9
#define ESLAM_WWB_LANES 1
#include "tests/rtl/test_wide_window_buffer.cpp"
