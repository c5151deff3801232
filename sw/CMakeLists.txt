# sw/: one folder per concern.
#   common/  images, errors, the generated tables shared with the RTL
#   feature/ the ORB extractor golden model, stage by stage (paper Fig. 4)
#   match/   the BRIEF matcher golden model (paper Fig. 6)
#   gen/     the generator of every table shared by RTL and software
#   io/      files: PNG loading, feature and match files, data lookup
#   driver/  the accelerator's register-level driver, over an abstract Bus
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
# real) with the generated register map only.
add_library(eslam_driver STATIC)
target_include_directories(eslam_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(driver)

add_subdirectory(cli)
