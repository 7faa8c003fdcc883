sslkit_test(test_eval SOURCES stats_test.cpp report_test.cpp restarts_test.cpp runner_test.cpp defense_model_test.cpp kick_sim_test.cpp fit_test.cpp full_chain_test.cpp DEPS sslkit_eval)
