sslkit_module(eval
  SOURCES stats.cpp report.cpp restarts.cpp runner.cpp outputs.cpp
  DEPS sslkit_core sslkit_geom nlohmann_json::nlohmann_json Threads::Threads)
