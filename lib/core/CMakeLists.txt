sslkit_module(core
  SOURCES cli.cpp diag.cpp progress.cpp signals.cpp
  DEPS CLI11::CLI11 Threads::Threads)
