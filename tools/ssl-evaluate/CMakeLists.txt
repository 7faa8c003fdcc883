file(GLOB EVALUATE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
sslkit_tool(ssl-evaluate SOURCES ${EVALUATE_SOURCES} DEPS sslkit_core)
# run / fit / merge (issue 9) live in lib/eval.
if(TARGET sslkit_eval)
  target_link_libraries(ssl-evaluate PRIVATE sslkit_eval)
endif()
# generate / serve (issue 3) live in lib/sim; they write logs and sockets with lib/io.
if(TARGET sslkit_sim)
  target_link_libraries(ssl-evaluate PRIVATE sslkit_sim sslkit_io)
endif()
# vision (issue 5) scores fusion output against truth with lib/vision.
if(TARGET sslkit_vision)
  target_link_libraries(ssl-evaluate PRIVATE sslkit_vision sslkit_io)
endif()
