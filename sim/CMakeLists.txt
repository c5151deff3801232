# sim/: the Verilator harness around the RTL: time and reset (sim_ctrl.h), the
# AXI memory model and bus masters, the driver's simulated bus.
add_library(eslam_sim INTERFACE)
target_include_directories(eslam_sim INTERFACE ${CMAKE_SOURCE_DIR})
