target_sources(eslam_dataset PRIVATE tum_sequence.cpp)
