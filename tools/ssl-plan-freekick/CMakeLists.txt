sslkit_tool(ssl-plan-freekick SOURCES main.cpp DEPS sslkit_core)
