// eslam_image_resizer at 4 source pixels a beat (Lanes 4, issue 17): the same
// tests as test_image_resizer.cpp, widths of every remainder mod 4 with garbage
// in the padding lanes, each beat's kept pixels (0 .. 4) as one output.
// verilator-params: -GLanes=4
#include "tests/rtl/test_image_resizer.cpp"
