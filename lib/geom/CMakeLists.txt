sslkit_module(geom
  SOURCES field.cpp rules.cpp
  DEPS sslkit_proto Eigen3::Eigen)
