target_sources(eslam_io PRIVATE image_io.cpp image_file.cpp feature_io.cpp records.cpp data_root.cpp tum_list.cpp)
