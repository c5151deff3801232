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

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d)

enable_testing()
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# Where tests and tools look for the TUM data when $ESLAM_DATA is not set.
set(ESLAM_DEFAULT_DATA "${CMAKE_SOURCE_DIR}/../shared/data/tum")

add_subdirectory(sw)
add_subdirectory(sim)
add_subdirectory(tests)
add_subdirectory(bench)
