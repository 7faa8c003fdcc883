sslkit_test(test_proto
  SOURCES vision_fixture_test.cpp referee_fixture_test.cpp tracked_fixture_test.cpp sim_fixture_test.cpp
  DEPS sslkit_proto)
