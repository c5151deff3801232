// eslam_orb_extractor at 2 pixels a clock (Lanes 2, issue 17: reader, level
// pipeline, resizer and row packer 2 pixels a beat): the same tests as
// test_orb_extractor.cpp, the result buffer bit for bit the golden model's.
// verilator-params: -GLanes=2
#include "tests/rtl/test_orb_extractor.cpp"
