# Multi-camera fusion, filtering, kick/chip detection and prediction (issue 5).
file(GLOB VISION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
sslkit_module(vision
  SOURCES ${VISION_SOURCES}
  DEPS sslkit_io sslkit_model nlohmann_json::nlohmann_json sslkit_geom sslkit_core sslkit_proto Eigen3::Eigen)
