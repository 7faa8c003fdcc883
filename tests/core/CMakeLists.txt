sslkit_test(test_core SOURCES rng_test.cpp diag_test.cpp DEPS sslkit_core)
