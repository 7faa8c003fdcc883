sslkit_test(test_eval SOURCES stats_test.cpp report_test.cpp restarts_test.cpp runner_test.cpp DEPS sslkit_eval)
