file(GLOB EVALUATE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
sslkit_tool(ssl-evaluate SOURCES ${EVALUATE_SOURCES} DEPS sslkit_core)
# run / fit / merge (issue 9) live in lib/eval.
if(TARGET sslkit_eval)
  target_link_libraries(ssl-evaluate PRIVATE sslkit_eval)
endif()
