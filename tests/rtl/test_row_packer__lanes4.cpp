// eslam_row_packer taking up to 4 bytes an input (Lanes 4, issue 17: the
// resizer's outputs at 4 pixels a clock, up to 3 bytes spilling into the next
// word): the same tests as test_row_packer.cpp.
// verilator-params: -GLanes=4
#include "tests/rtl/test_row_packer.cpp"
