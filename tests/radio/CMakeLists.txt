sslkit_test(test_radio
  SOURCES codec_test.cpp sender_test.cpp transport_test.cpp
  DEPS sslkit_radio util)
