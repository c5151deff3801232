target_sources(eslam_model PRIVATE image.cpp)
