file(GLOB VISION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
sslkit_test(test_vision SOURCES ${VISION_TESTS} DEPS sslkit_vision sslkit_sim)
if(TARGET ssl-vision-fuse)
  add_dependencies(test_vision ssl-vision-fuse)  # tool_test runs the real binary
endif()
