# sim/: the Verilator harness around the RTL: time and reset (sim_ctrl.h), the
# AXI memory model and bus masters, the driver's simulated bus.
# axi_mem needs no Verilator header (it binds to ports through pointers), so the
# library builds with the project's -Wall -Wextra -Wpedantic; sim_ctrl.h
# includes verilated.h, which the verilated targets bring.
add_library(eslam_sim STATIC axi_mem.cpp)
target_include_directories(eslam_sim PUBLIC ${CMAKE_SOURCE_DIR})
