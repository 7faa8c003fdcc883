# tests/ mirrors lib/; pipeline/ runs the real binaries.
foreach(dir core geom proto io model logcut sim vision plan radio eval pipeline firmware)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
