// eslam_image_resizer at 2 source pixels a beat (Lanes 2, issue 17): the same
// tests as test_image_resizer.cpp, odd widths with garbage in the padding lane,
// each beat's kept pixels (0, 1 or 2) as one output.
// verilator-params: -GLanes=2
#include "tests/rtl/test_image_resizer.cpp"
