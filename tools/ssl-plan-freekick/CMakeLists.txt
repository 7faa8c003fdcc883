sslkit_tool(ssl-plan-freekick SOURCES main.cpp DEPS sslkit_plan sslkit_io sslkit_core)
target_compile_definitions(ssl-plan-freekick PRIVATE SSLKIT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
