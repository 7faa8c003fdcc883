sslkit_test(test_sim SOURCES world_test.cpp referee_test.cpp camera_test.cpp server_test.cpp DEPS sslkit_sim)
