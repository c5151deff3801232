// eslam_row_packer taking up to 2 bytes an input (Lanes 2, issue 17: the
// resizer's outputs at 2 pixels a clock): the same tests as test_row_packer.cpp.
// verilator-params: -GLanes=2
#include "tests/rtl/test_row_packer.cpp"
