// eslam_wide_window_buffer as a 4-lane Score Cache: 3x3 windows, 2R = 2 not a
// multiple of the lanes (beat 0 of a row already shows lanes 2 and 3): the
// same tests as test_wide_window_buffer.cpp.
// verilator-params: -GSize=3 -GLanes=4
#define ESLAM_WWB_SIZE 3
#define ESLAM_WWB_LANES 4
#include "tests/rtl/test_wide_window_buffer.cpp"
