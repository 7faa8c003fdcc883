sslkit_module(io
  SOURCES bytes.cpp gzip.cpp log_file.cpp stream.cpp endpoint.cpp udp.cpp serial.cpp source.cpp
  DEPS sslkit_core sslkit_proto ZLIB::ZLIB)
