# libFuzzer targets, one per file parser (fuzz/entries.h): fuzz_NAME runs
# eslam::fuzz::NAME. Only with -DESLAM_FUZZ=ON and clang++ (the top level adds
# -fsanitize=fuzzer-no-link,address,undefined to all code); `make fuzz` builds
# and runs them with the seeds in fuzz/corpus/NAME/.
add_library(eslam_fuzz_entries STATIC entries.cpp)
target_include_directories(eslam_fuzz_entries PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(eslam_fuzz_entries PUBLIC eslam_camera eslam_dataset eslam_eval eslam_io)

set(ESLAM_FUZZ_TARGETS tum_list trajectory tum_sequence camera_settings feature_text records)
add_custom_target(eslam_fuzzers)
foreach(name ${ESLAM_FUZZ_TARGETS})
  add_executable(fuzz_${name} fuzz_main.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE ESLAM_FUZZ_ENTRY=${name})
  target_link_libraries(fuzz_${name} PRIVATE eslam_fuzz_entries)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(eslam_fuzzers fuzz_${name})
endforeach()
