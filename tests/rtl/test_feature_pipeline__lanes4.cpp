// verilator-params: -GLanes=4
// eslam_feature_pipeline at 4 pixels a beat (issue 17): the same tests as
// test_feature_pipeline.cpp, every record bit for bit as the model's; a beat of
// 4 centres can hold 2 survivors, which the merge takes in one beat.
#include "tests/rtl/test_feature_pipeline.cpp"
