sslkit_module(sim
  SOURCES world.cpp referee.cpp controllers.cpp episode.cpp
  DEPS sslkit_model sslkit_geom sslkit_core sslkit_proto)
