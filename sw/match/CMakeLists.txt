target_sources(eslam_model PRIVATE brief_matcher.cpp guided_map.cpp guided_matcher.cpp)
