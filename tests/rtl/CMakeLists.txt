# RTL unit tests: tests/rtl/test_NAME.cpp drives rtl/eslam_NAME.sv, verilated,
# against the matching golden-model stage; the ctest is called rtl_NAME.
find_package(verilator REQUIRED HINTS /usr/share/verilator)

file(GLOB ESLAM_RTL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# Verilator gets the package and the tested module; the modules it
# instantiates are found by name in rtl/ (-y), so no other file is parsed.
# test_MODULE.cpp tests eslam_MODULE with its default parameters;
# test_MODULE__VARIANT.cpp tests it with the overrides on the file's line
# "// verilator-params: -GName=value ...".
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
  target_link_libraries(${name} PRIVATE eslam_test_support GTest::gtest_main eslam_sim)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  verilate(${name}
    SOURCES ${CMAKE_SOURCE_DIR}/rtl/eslam_pkg.sv ${CMAKE_SOURCE_DIR}/rtl/${module}.sv
    TOP_MODULE ${module} PREFIX V${module}
    VERILATOR_ARGS --assert -O2 -y ${CMAKE_SOURCE_DIR}/rtl ${params})  # lint (-Wall) is `make lint`'s job
  # Verilator's own runtime is not -Wall -Wextra clean; keep our warnings for our code.
  target_include_directories(${name} SYSTEM PRIVATE ${VERILATOR_ROOT}/include)
  target_compile_options(${name} PRIVATE -Wno-unused-parameter -Wno-format -Wno-pedantic)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endforeach()
