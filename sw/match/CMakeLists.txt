target_sources(eslam_model PRIVATE brief_matcher.cpp guided_matcher.cpp)
