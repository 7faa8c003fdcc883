sslkit_test(test_io
  SOURCES bytes_test.cpp gzip_test.cpp log_file_test.cpp stream_test.cpp endpoint_test.cpp net_test.cpp source_test.cpp
  DEPS sslkit_io)
