sslkit_test(test_radio
  SOURCES codec_test.cpp sender_test.cpp transport_test.cpp
  DEPS sslkit_radio util)
# End to end: the real ssl-radio binary against a pty and UDP stand-ins.
sslkit_test(test_radio_e2e SOURCES e2e_test.cpp DEPS sslkit_radio util)
add_dependencies(test_radio_e2e ssl-radio)
