// eslam_brief_matcher with a 64-entry cache of 4 lanes and 64 queries: the
// same tests as test_brief_matcher.cpp with many tiles.
// verilator-params: -GCacheSize=64 -GLanes=4 -GMaxQueries=64
#define ESLAM_TEST_CACHE 64
#define ESLAM_TEST_LANES 4
#define ESLAM_TEST_QUERIES 64
#include "tests/rtl/test_brief_matcher.cpp"
