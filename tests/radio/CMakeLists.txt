sslkit_test(test_radio SOURCES codec_test.cpp DEPS sslkit_radio)
