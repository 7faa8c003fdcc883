sslkit_tool(ssl-radio SOURCES main.cpp DEPS sslkit_core)
