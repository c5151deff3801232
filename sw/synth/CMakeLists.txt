target_sources(eslam_synth PRIVATE texture.cpp scene.cpp trajectory.cpp renderer.cpp plane_view.cpp
                                   writer.cpp)
