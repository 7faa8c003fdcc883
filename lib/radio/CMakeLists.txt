# Radio: the frame codec shared with the firmware (codec.*, freestanding: keep it free of
# everything but <cstdint>/<cstddef>/<cstring>) and the host sender engine and transports.
sslkit_module(radio
  SOURCES codec.cpp sender.cpp stats.cpp transport.cpp sim_packets.cpp sim_transport.cpp runner.cpp realtime.cpp
  DEPS sslkit_core sslkit_io sslkit_proto Threads::Threads)
