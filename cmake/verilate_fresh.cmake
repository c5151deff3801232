# eslam_verilate_fresh(TARGET PREFIX): call before verilate(TARGET ... PREFIX
# PREFIX). verilate() keeps the file list of its last Verilator run
# (CMakeFiles/TARGET.dir/PREFIX.dir/PREFIX_copy.cmake) and only runs Verilator
# again at configure time when its arguments change; the list names every RTL
# file the model read (PREFIX_DEPS), so once one of them is removed or renamed
# (a module retired, as eslam_window_buffer was) configuring an existing build
# folder fails with "Cannot find source file". This drops such a list, so that
# verilate() runs Verilator again on the sources as they are now.
function(eslam_verilate_fresh target prefix)
  set(list "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/${target}.dir/${prefix}.dir/${prefix}_copy.cmake")
  if(NOT EXISTS "${list}")
    return()
  endif()
  file(STRINGS "${list}" deps REGEX "^set\\(${prefix}_DEPS ")
  string(REGEX MATCHALL "\"[^\"]+\"" paths "${deps}")
  foreach(p IN LISTS paths)
    string(REPLACE "\"" "" p "${p}")
    if(NOT EXISTS "${p}")
      message(STATUS "${target}: ${p} is gone since the last Verilator run; verilating ${prefix} again")
      file(REMOVE "${list}")
      return()
    endif()
  endforeach()
endfunction()
