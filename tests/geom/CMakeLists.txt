sslkit_test(test_geom SOURCES field_test.cpp DEPS sslkit_geom)
