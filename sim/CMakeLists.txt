# sim/: the Verilator harness around the RTL: time and reset (sim_ctrl.h), the
# AXI memory model and bus masters, the driver's simulated bus.
# axi_mem needs no Verilator header (it binds to ports through pointers), so the
# library builds with the project's -Wall -Wextra -Wpedantic; sim_ctrl.h
# includes verilated.h, which the verilated targets bring.
add_library(eslam_sim STATIC axi_mem.cpp)
target_include_directories(eslam_sim PUBLIC ${CMAKE_SOURCE_DIR})
# axi_lite_master.h (header-only) puts the driver's Bus on a verilated slave.
target_link_libraries(eslam_sim PUBLIC eslam_driver)

# The verilated accelerator (rtl/eslam_top.v, flat AXI ports) behind the memory model and the
# driver: what `eslam extract --backend rtl` and `eslam sim` run.
find_package(verilator REQUIRED HINTS /usr/share/verilator)
add_library(eslam_rtl STATIC rtl_accelerator.cpp)
target_link_libraries(eslam_rtl PUBLIC eslam_sim eslam_driver eslam_io eslam_model)
target_include_directories(eslam_rtl SYSTEM PRIVATE ${VERILATOR_ROOT}/include)
target_compile_options(eslam_rtl PRIVATE -Wno-unused-parameter -Wno-format -Wno-pedantic)
# Switching activity (sim/activity.h): SAIF from a windowed FST, read back
# with the fstapi reader that verilated_fst_c.cpp compiles into the model.
target_sources(eslam_rtl PRIVATE activity.cpp)
target_include_directories(eslam_rtl SYSTEM PRIVATE ${VERILATOR_ROOT}/include/gtkwave)
# The design files come from rtl/sources.f, the one list (package first) that
# lint, yosys and Vivado read too; editing it re-runs CMake.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/rtl/sources.f)
file(STRINGS ${CMAKE_SOURCE_DIR}/rtl/sources.f ESLAM_RTL_LIST)
set(ESLAM_RTL_SOURCES "")
foreach(line ${ESLAM_RTL_LIST})
  string(REGEX REPLACE "#.*$" "" line "${line}")
  string(STRIP "${line}" line)
  if(line)
    list(APPEND ESLAM_RTL_SOURCES ${CMAKE_SOURCE_DIR}/${line})
  endif()
endforeach()
# ESLAM_VERILATOR_OPT_LIST: the top-level CMakeLists.txt (ESLAM_VERILATOR_OPT).
# ESLAM_EXTRACT_LANES: the configuration simulated, eslam_top's EXTRACT_LANES
# (pixels a clock through the extractor's level pipeline, 1, 2 or 4; a build
# folder of its own per configuration: docs/rtl-architecture.md).
set(ESLAM_EXTRACT_LANES 4 CACHE STRING "eslam_top's EXTRACT_LANES in the verilated accelerator (1, 2 or 4)")
if(NOT ESLAM_EXTRACT_LANES MATCHES "^[124]$")
  message(FATAL_ERROR "ESLAM_EXTRACT_LANES must be 1, 2 or 4, not '${ESLAM_EXTRACT_LANES}'")
endif()
eslam_verilate_fresh(eslam_rtl Veslam_top)
verilate(eslam_rtl
  SOURCES ${ESLAM_RTL_SOURCES}
  TOP_MODULE eslam_top PREFIX Veslam_top TRACE_FST
  VERILATOR_ARGS --assert ${ESLAM_VERILATOR_OPT_LIST} -y ${CMAKE_SOURCE_DIR}/rtl
                 -GEXTRACT_LANES=${ESLAM_EXTRACT_LANES})
target_compile_definitions(eslam_rtl PUBLIC ESLAM_EXTRACT_LANES=${ESLAM_EXTRACT_LANES})

# The verilated accelerator as the SLAM's front end (`eslam run --backend rtl`).
# Header-only (sim/rtl_front_end.h): the shared slam::AcceleratorFrontEnd over RtlAccelerator.
add_library(eslam_rtl_front_end INTERFACE)
target_link_libraries(eslam_rtl_front_end INTERFACE eslam_rtl eslam_slam)
