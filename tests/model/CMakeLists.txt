sslkit_test(test_model SOURCES ball_model_test.cpp robot_model_test.cpp DEPS sslkit_model)
