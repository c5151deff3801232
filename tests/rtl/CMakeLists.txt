# RTL unit tests: tests/rtl/test_NAME.cpp drives rtl/eslam_NAME.sv, verilated,
# against the matching golden-model stage; the ctest is called rtl_NAME.
find_package(verilator REQUIRED HINTS /usr/share/verilator)

file(GLOB ESLAM_RTL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)

# Verilator's runtime, compiled once for all the unit tests (verilate() would
# compile it into each, about 7 s of CPU apiece): none of them traces or
# covers, so one build with those features off fits every model.
find_package(Threads REQUIRED)
add_library(eslam_verilated_runtime STATIC
  ${VERILATOR_ROOT}/include/verilated.cpp ${VERILATOR_ROOT}/include/verilated_threads.cpp)
target_include_directories(eslam_verilated_runtime SYSTEM PUBLIC
  ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
target_compile_definitions(eslam_verilated_runtime PUBLIC
  VM_COVERAGE=0 VM_SC=0 VM_TRACE=0 VM_TRACE_VCD=0 VM_TRACE_FST=0)
target_compile_options(eslam_verilated_runtime PRIVATE -w)
target_link_libraries(eslam_verilated_runtime PUBLIC Threads::Threads)
# Verilator gets the package and the tested module; the modules it
# instantiates are found by name in rtl/ (-y), so no other file is parsed.
# test_MODULE.cpp tests eslam_MODULE with its default parameters;
# test_MODULE__VARIANT.cpp tests it with the overrides on the file's line
# "// verilator-params: -GName=value ...", each also a C++ define
# ESLAM_PARAM_Name=value, so the test reads the parameters the model was built
# with (tests/rtl/lanes.h).
# Seeds of the random-initial-state runs of every RTL unit test.
set(ESLAM_RAND_RESET_SEEDS 1 2 CACHE STRING "ESLAM_RAND_RESET seeds the RTL unit tests also run under")

foreach(f ${ESLAM_RTL_TESTS})
  get_filename_component(file ${f} NAME_WE)
  string(REGEX REPLACE "^test_" "rtl_" name ${file})   # rtl_nms beside the model's test_nms
  string(REGEX REPLACE "^test_([a-z0-9_]+)__[a-z0-9_]+$" "test_\\1" base ${file})
  string(REGEX REPLACE "^test_" "eslam_" module ${base})
  set(params "")
  file(STRINGS ${f} param_line REGEX "^// verilator-params:")
  if(param_line)
    string(REGEX REPLACE "^// verilator-params:[ ]*" "" params "${param_line}")
    separate_arguments(params)
  endif()
  add_executable(${name} ${f})
  # Each -GName=value also as ESLAM_PARAM_Name for the test's C++ (tests/rtl/lanes.h).
  foreach(p ${params})
    if(p MATCHES "^-G([A-Za-z0-9_]+)=(.+)$")
      target_compile_definitions(${name} PRIVATE ESLAM_PARAM_${CMAKE_MATCH_1}=${CMAKE_MATCH_2})
    endif()
  endforeach()
  target_link_libraries(${name} PRIVATE eslam_test_support eslam_gtest_main eslam_sim)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  eslam_verilate_fresh(${name} V${module})
  verilate(${name}
    SOURCES ${CMAKE_SOURCE_DIR}/rtl/eslam_pkg.sv ${CMAKE_SOURCE_DIR}/rtl/${module}.sv
    TOP_MODULE ${module} PREFIX V${module}
    VERILATOR_ARGS --assert ${ESLAM_VERILATOR_OPT_LIST} -y ${CMAKE_SOURCE_DIR}/rtl ${params})  # lint (-Wall) is `make lint`'s job
  get_target_property(sources ${name} SOURCES)
  list(FILTER sources EXCLUDE REGEX "^${VERILATOR_ROOT}/include/")
  set_property(TARGET ${name} PROPERTY SOURCES ${sources})
  target_link_libraries(${name} PRIVATE eslam_verilated_runtime)
  # Verilator's own runtime is not -Wall -Wextra clean; keep our warnings for our code.
  target_include_directories(${name} SYSTEM PRIVATE ${VERILATOR_ROOT}/include)
  target_compile_options(${name} PRIVATE -Wno-unused-parameter -Wno-format -Wno-pedantic)
  add_test(NAME ${name} COMMAND ${name})
  eslam_test_properties(${name})
  # The same test from random initial state (sim/sim_ctrl.h): a flop that
  # matters and has no reset fails one of these.
  foreach(seed ${ESLAM_RAND_RESET_SEEDS})
    add_test(NAME ${name}__rand${seed} COMMAND ${name})
    eslam_test_properties(${name}__rand${seed})
    set_property(TEST ${name}__rand${seed} APPEND PROPERTY ENVIRONMENT ESLAM_RAND_RESET=${seed})
  endforeach()
endforeach()
