target_sources(eslam_camera PRIVATE camera.cpp)
