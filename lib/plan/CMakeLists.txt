sslkit_module(plan
  SOURCES maxq.cpp rules_check.cpp race.cpp routines.cpp defense.cpp opponent.cpp formation.cpp
          freekick_domain.cpp freekick_planner.cpp skills.cpp controller.cpp stream_loop.cpp
  DEPS sslkit_core sslkit_geom sslkit_model sslkit_io sslkit_proto nlohmann_json::nlohmann_json)
