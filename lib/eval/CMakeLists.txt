# The built-in opponent models are compiled in from data/defense-models/*.json.
file(GLOB SSLKIT_DEFENSE_MODEL_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/defense-models/*.json)
set(SSLKIT_BUILTIN_MODELS_CPP ${CMAKE_CURRENT_BINARY_DIR}/builtin_models.cpp)
add_custom_command(OUTPUT ${SSLKIT_BUILTIN_MODELS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${SSLKIT_BUILTIN_MODELS_CPP} -DDIR=${PROJECT_SOURCE_DIR}/data/defense-models
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_models.cmake
  DEPENDS ${SSLKIT_DEFENSE_MODEL_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_models.cmake
  COMMENT "Embedding the built-in defence models")

sslkit_module(eval
  SOURCES stats.cpp report.cpp restarts.cpp runner.cpp outputs.cpp defense_model.cpp model_defender.cpp kick_sim.cpp batch.cpp fit.cpp record.cpp planner_attacker.cpp full_chain.cpp learn_common.cpp initial_learn.cpp routine_learn.cpp
          ${SSLKIT_BUILTIN_MODELS_CPP}
  DEPS sslkit_core sslkit_geom sslkit_io sslkit_logcut sslkit_plan sslkit_sim sslkit_vision sslkit_radio nlohmann_json::nlohmann_json Threads::Threads)
# Default routine book (data/routines/routines.json) for the planner policies.
target_compile_definitions(sslkit_eval PRIVATE SSLKIT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
