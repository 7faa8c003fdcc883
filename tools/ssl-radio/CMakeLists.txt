sslkit_tool(ssl-radio SOURCES main.cpp DEPS sslkit_radio sslkit_io sslkit_core)
