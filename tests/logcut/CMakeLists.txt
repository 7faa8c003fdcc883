sslkit_test(test_logcut SOURCES names_time_test.cpp cutter_test.cpp info_test.cpp run_test.cpp DEPS sslkit_logcut)
