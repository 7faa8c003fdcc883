sslkit_tool(ssl-logcut SOURCES main.cpp DEPS sslkit_logcut)
