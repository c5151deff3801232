target_sources(eslam_gen PRIVATE tables_gen.cpp regmap_gen.cpp axi_gen.cpp emit_cpp.cpp emit_sv.cpp)
add_executable(eslam-gen gen_main.cpp)
target_link_libraries(eslam-gen PRIVATE eslam_gen)
set_target_properties(eslam-gen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
