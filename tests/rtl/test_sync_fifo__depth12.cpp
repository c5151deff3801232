// verilator-params: -GWidth=16 -GDepth=12
// eslam_sync_fifo with a depth that is not a power of two (the pointers wrap
// at Depth; the feature pipeline's survivor FIFO is 4 x MaxWidth deep): the
// tests of test_sync_fifo.cpp.
#define ESLAM_FIFO_DEPTH 12
#include "test_sync_fifo.cpp"  // NOLINT(bugprone-suspicious-include)
