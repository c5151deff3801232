// eslam_orb_extractor at 4 pixels a clock (Lanes 4, issue 17: reader, level
// pipeline, resizer and row packer 4 pixels a beat): the same tests as
// test_orb_extractor.cpp, the result buffer bit for bit the golden model's.
// verilator-params: -GLanes=4
#include "tests/rtl/test_orb_extractor.cpp"
