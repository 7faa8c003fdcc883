sslkit_tool(ssl-vision-fuse SOURCES main.cpp DEPS sslkit_core)
