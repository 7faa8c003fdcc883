sslkit_tool(ssl-evaluate SOURCES main.cpp DEPS sslkit_core)
