// eslam_axi_read_master with 4-byte transfers and padded row ends (OutBytes 4,
// PadLast 1: the ORB Extractor's reader at 4 pixels a clock, issue 17): the
// same tests as test_axi_read_master.cpp on the same odd widths, each row
// ceil(width / 4) transfers whose last one carries the next bytes of memory.
// verilator-params: -GOutBytes=4 -GPadLast=1
#include "tests/rtl/test_axi_read_master.cpp"
