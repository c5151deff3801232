add_executable(eslam_bench bench_extract.cpp)
target_link_libraries(eslam_bench PRIVATE eslam_io eslam_model benchmark::benchmark ${OpenCV_LIBS})
target_include_directories(eslam_bench PRIVATE ${CMAKE_SOURCE_DIR}/sw ${CMAKE_SOURCE_DIR})
set_target_properties(eslam_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Stage by stage (bench_stages.cpp): where extract_features spends its time.
add_executable(eslam_bench_stages bench_stages.cpp)
target_link_libraries(eslam_bench_stages PRIVATE eslam_io eslam_model benchmark::benchmark ${OpenCV_LIBS})
target_include_directories(eslam_bench_stages PRIVATE ${CMAKE_SOURCE_DIR}/sw ${CMAKE_SOURCE_DIR})
set_target_properties(eslam_bench_stages PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Bundle adjustment (bench_bundle.cpp): its residuals, autodiff against the
# hand-written Jacobians, and whole local / whole-map adjustments.
add_executable(eslam_bench_bundle bench_bundle.cpp)
target_link_libraries(eslam_bench_bundle PRIVATE eslam_slam benchmark::benchmark)
target_include_directories(eslam_bench_bundle PRIVATE ${CMAKE_SOURCE_DIR}/sw ${CMAKE_SOURCE_DIR})
set_target_properties(eslam_bench_bundle PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
