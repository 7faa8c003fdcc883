# Radio: the frame codec shared with the firmware (codec.*, freestanding) and the host sender.
sslkit_module(radio SOURCES codec.cpp DEPS sslkit_core)
