// eslam_axi_read_master with 2-byte transfers and padded row ends (OutBytes 2,
// PadLast 1: the ORB Extractor's reader at 2 pixels a clock, issue 17): the
// same tests as test_axi_read_master.cpp on the same odd widths, each row
// ceil(width / 2) transfers whose last one carries the next byte of memory.
// verilator-params: -GOutBytes=2 -GPadLast=1
#include "tests/rtl/test_axi_read_master.cpp"
