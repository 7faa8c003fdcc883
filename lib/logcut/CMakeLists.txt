sslkit_module(logcut
  SOURCES names.cpp time_spec.cpp wire.cpp referee_state.cpp cutter.cpp merge.cpp info.cpp run.cpp
  DEPS sslkit_core sslkit_io sslkit_proto nlohmann_json::nlohmann_json)
