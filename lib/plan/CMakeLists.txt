sslkit_module(plan
  SOURCES maxq.cpp
  DEPS sslkit_core sslkit_geom)
