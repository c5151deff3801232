# One ctest per test file; the tree mirrors sw/.
add_library(eslam_test_support STATIC support/tum_data.cpp support/images.cpp support/shell.cpp support/temp_dir.cpp
  support/eslam_cli.cpp)
target_include_directories(eslam_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/sw)
target_link_libraries(eslam_test_support PUBLIC eslam_io eslam_model GTest::gtest GTest::gmock)
# support/eslam_cli.cpp runs the eslam binary of this build.
target_compile_definitions(eslam_test_support PRIVATE ESLAM_BINARY_DIR="${CMAKE_BINARY_DIR}")

# Every ctest: a time limit (a hang guard, with room for a loaded machine:
# the simulations of real frames take minutes), and a binary in which something skipped
# (GTEST_SKIP, e.g. for missing TUM data outside CI) and nothing failed
# reported by ctest as skipped, not as passed (support/gtest_main.cpp exits
# with 77 then; a failure still fails).
function(eslam_test_properties name)
  set_tests_properties(${name} PROPERTIES TIMEOUT 1500 SKIP_RETURN_CODE 77)
endfunction()

# main() for every test binary (instead of GTest::gtest_main).
add_library(eslam_gtest_main STATIC support/gtest_main.cpp)
target_link_libraries(eslam_gtest_main PUBLIC GTest::gtest)

function(eslam_test file)
  get_filename_component(name ${file} NAME_WE)
  add_executable(${name} ${file})
  target_link_libraries(${name} PRIVATE eslam_test_support eslam_gtest_main ${ARGN})
  target_compile_definitions(${name} PRIVATE
    ESLAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" ESLAM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  eslam_test_properties(${name})
endfunction()

file(GLOB_RECURSE ESLAM_TEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
list(FILTER ESLAM_TEST_FILES EXCLUDE REGEX "/rtl/")
foreach(f ${ESLAM_TEST_FILES})
  if(f MATCHES "/gen/")
    eslam_test(${f} eslam_gen)
  elseif(f MATCHES "/driver/")
    eslam_test(${f} eslam_driver)
  elseif(f MATCHES "/dataset/|/camera/|/eval/")
    eslam_test(${f} eslam_dataset eslam_camera eslam_eval)
    if(f MATCHES "_cli\\.cpp$")  # runs the eslam binary
      get_filename_component(name ${f} NAME_WE)
      add_dependencies(${name} eslam)
    endif()
  elseif(f MATCHES "/synth/")
    eslam_test(${f} eslam_synth eslam_slam eslam_dataset eslam_camera eslam_eval)
  elseif(f MATCHES "/slam/")
    eslam_test(${f} eslam_slam eslam_dataset eslam_eval)
  elseif(f MATCHES "/fuzz/")  # the fuzz entries (fuzz/entries.h) on saved inputs
    eslam_test(${f} eslam_camera eslam_dataset eslam_eval)
    get_filename_component(name ${f} NAME_WE)
    target_sources(${name} PRIVATE ${CMAKE_SOURCE_DIR}/fuzz/entries.cpp)
    target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  elseif(f MATCHES "/sim/")
    eslam_test(${f} eslam_rtl eslam_rtl_front_end eslam_dataset eslam_camera eslam_eval)
  elseif(f MATCHES "/cli/")
    eslam_test(${f})
    get_filename_component(name ${f} NAME_WE)
    add_dependencies(${name} eslam)
  else()
    eslam_test(${f})
  endif()
endforeach()

# The RTL unit tests (one verilated model each, 25 of them) are left out of the
# sanitizer build: the models are not instrumented anyway (CMakeLists.txt) and
# building them a second time took a third of CI's time; the harness they share
# (sim/axi_mem, the driver, the records) stays under ASan through the
# end-to-end tests of tests/sim on eslam_top (docs/reliability.md).
if(NOT ESLAM_SANITIZE)
  add_subdirectory(rtl)
endif()
