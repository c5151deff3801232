target_sources(eslam_eval PRIVATE associate.cpp trajectory.cpp error_stats.cpp ate.cpp rpe.cpp)
