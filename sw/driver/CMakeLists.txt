target_sources(eslam_driver PRIVATE accelerator.cpp)
