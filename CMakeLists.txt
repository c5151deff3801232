# eslam: an open reimplementation of eSLAM (Liu et al., DAC 2019).
# One CMake build for all C++: the golden model, the SLAM host code, the CLI,
# the generators, the tests and the benchmarks. The Makefile is the front door.
cmake_minimum_required(VERSION 3.25)
project(eslam VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic)

# `make test-asan`: AddressSanitizer + UndefinedBehaviorSanitizer on all of our
# C++, the verilated models included (docs/reliability.md).
option(ESLAM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(ESLAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# `make fuzz`: libFuzzer targets for the file parsers (fuzz/), clang only.
option(ESLAM_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang++)" OFF)
if(ESLAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ESLAM_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d)

enable_testing()
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# Where tests and tools look for the TUM data when $ESLAM_DATA is not set.
set(ESLAM_DEFAULT_DATA "${CMAKE_SOURCE_DIR}/../shared/data/tum")

# Verilator's own optimisation flags for every verilated model (sim/ and
# tests/rtl); their C++ is compiled with the build type's flags (-O3 in
# Release). The unroll limits let Verilator unroll the RTL's loops over a
# window's rows and columns (up to 31 x 31), whose variable-index writes into
# wide vectors otherwise run as library calls each cycle: the 4-lane model
# simulates twice as fast. The figures behind the default: docs/performance.md,
# Verilator flags.
set(ESLAM_VERILATOR_OPT "-O2 --unroll-count 1024 --unroll-stmts 100000" CACHE STRING
    "Verilator optimisation flags of the verilated models")
separate_arguments(ESLAM_VERILATOR_OPT_LIST UNIX_COMMAND "${ESLAM_VERILATOR_OPT}")

include(cmake/verilate_fresh.cmake)
add_subdirectory(sw)
add_subdirectory(sim)
add_subdirectory(tests)
add_subdirectory(bench)
if(ESLAM_FUZZ)
  add_subdirectory(fuzz)
endif()
# The C++ that verilate() generates (and Verilator's runtime) is left out of
# the sanitizers: instrumented, its 17 MB take hours to compile at -j1 on two
# cores. Our harness, driver and tests around it stay instrumented.
if(ESLAM_SANITIZE)
  foreach(dir sim)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target ${targets})
      get_target_property(sources ${target} SOURCES)
      list(FILTER sources INCLUDE REGEX "/V[^/]*\\.dir/|/verilator/include/")
      if(sources)
        set_source_files_properties(${sources} DIRECTORY ${dir} PROPERTIES COMPILE_OPTIONS
                                    "-fno-sanitize=all;-g0")
      endif()
    endforeach()
  endforeach()
endif()
