// eslam_match_core with a small cache of 9 words x 4 lanes (depth not a power
// of two): the same tests as test_match_core.cpp, many tiles.
// verilator-params: -GCacheSize=36 -GLanes=4
#define ESLAM_MATCHER_LANES 4
#define ESLAM_MATCHER_CACHE_SIZE 36
#include "tests/rtl/test_match_core.cpp"
