# sw/: one folder per concern.
#   common/  images, errors, the generated tables shared with the RTL
#   feature/ the ORB extractor golden model, stage by stage (paper Fig. 4)
#   match/   the BRIEF matcher golden model (paper Fig. 6)
#   gen/     the generator of every table shared by RTL and software
#   io/      files: PNG loading, feature and match files, data lookup
#   driver/  the accelerator's register-level driver, over an abstract Bus
#   eval/    trajectories, time-stamp association, ATE and RPE (TUM's rules)
#   dataset/ TUM RGB-D sequences: associated RGB-depth frames, ground truth
#   camera/  pinhole + distortion camera, TUM presets, YAML settings
#   slam/    the ARM-side SLAM: tracking (FM, PE, PO), key frames, map updating
#   board/   the accelerator on the board (UIO registers, u-dma-buf) as the SLAM front end
#   cli/     the eslam command

# The bit-exact golden model: integer arithmetic only, no library calls.
add_library(eslam_model STATIC)
target_include_directories(eslam_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(common)
add_subdirectory(feature)
add_subdirectory(match)

# Generator of the shared tables (checked-in output; see docs/spec.md).
add_library(eslam_gen STATIC)
target_include_directories(eslam_gen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(gen)

# File and image I/O at the edge (OpenCV lives here, never in the model).
add_library(eslam_io STATIC)
target_include_directories(eslam_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eslam_io PUBLIC eslam_model ${OpenCV_LIBS})
target_include_directories(eslam_io SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(eslam_io PRIVATE ESLAM_DEFAULT_DATA="${ESLAM_DEFAULT_DATA}")
add_subdirectory(io)

# Register-level driver: programs the accelerator through a Bus (simulated or
# real) with the generated register map only; FrameSession, the record path of
# both front ends, unpacks the records with io/records.h.
add_library(eslam_driver STATIC)
target_include_directories(eslam_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eslam_driver PUBLIC eslam_io)
add_subdirectory(driver)

# Trajectory evaluation as TUM's scripts do it (Eigen only, no OpenCV).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(eslam_eval STATIC)
target_include_directories(eslam_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eslam_eval PUBLIC Eigen3::Eigen)
add_subdirectory(eval)

# TUM RGB-D sequence input: rgb/depth lists associated, depth maps in metres.
add_library(eslam_dataset STATIC)
target_include_directories(eslam_dataset PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eslam_dataset PUBLIC eslam_io eslam_eval ${OpenCV_LIBS})
add_subdirectory(dataset)

# Camera model and settings (cv::undistortPoints lives in calib3d).
if(NOT TARGET opencv_calib3d)
  message(FATAL_ERROR "OpenCV's calib3d module is missing: install libopencv-calib3d-dev")
endif()
add_library(eslam_camera STATIC)
target_include_directories(eslam_camera PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eslam_camera PUBLIC eslam_dataset opencv_calib3d ${OpenCV_LIBS})
add_subdirectory(camera)

# The ARM-side SLAM (paper section 2.1): FE/FM through a FrontEnd, PnP +
# RANSAC, Ceres LM pose optimisation, key-frame map updating, the pipeline.
find_package(Ceres REQUIRED)
find_package(Threads REQUIRED)
add_library(eslam_slam STATIC)
target_include_directories(eslam_slam PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eslam_slam PUBLIC eslam_model eslam_camera eslam_dataset eslam_driver Ceres::ceres opencv_calib3d
                      ${OpenCV_LIBS} Threads::Threads)
add_subdirectory(slam)

# The accelerator on the board as the SLAM's front end (UIO + u-dma-buf).
add_library(eslam_board STATIC board/fpga_front_end.cpp)
target_include_directories(eslam_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eslam_board PUBLIC eslam_slam eslam_driver eslam_io)

# The built-in synthetic RGB-D sequence: a textured room ray-cast with exact
# depth along a seeded hand-held path, written in the TUM layout (OpenCV only
# to write the PNGs).
add_library(eslam_synth STATIC)
target_include_directories(eslam_synth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eslam_synth PUBLIC eslam_model Eigen3::Eigen ${OpenCV_LIBS})
target_include_directories(eslam_synth SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
add_subdirectory(synth)

add_subdirectory(cli)
