sslkit_module(sim
  SOURCES world.cpp referee.cpp controllers.cpp episode.cpp camera.cpp scenario.cpp server.cpp
  DEPS sslkit_model sslkit_io sslkit_geom sslkit_core sslkit_proto)
