// verilator-params: -GLanes=2
// eslam_feature_pipeline at 2 pixels a beat (issue 17): the same tests as
// test_feature_pipeline.cpp, every record bit for bit as the model's.
#include "tests/rtl/test_feature_pipeline.cpp"
