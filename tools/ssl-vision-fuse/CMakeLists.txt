sslkit_tool(ssl-vision-fuse SOURCES main.cpp DEPS sslkit_vision sslkit_io sslkit_core)
