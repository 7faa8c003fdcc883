sslkit_module(model
  SOURCES ball_model.cpp robot_model.cpp intercept.cpp
  DEPS sslkit_geom sslkit_proto Eigen3::Eigen)
