# Modules, bottom-up; each depends only on those listed before it.
foreach(module core geom io model logcut sim vision plan radio eval)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
