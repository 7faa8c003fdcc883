#pragma once
// SIGINT/SIGTERM request a clean stop: loops poll stop_requested(), then flush and
// close their outputs. SIGPIPE is ignored so a closed pipe surfaces as EPIPE.
namespace sslkit {

void install_signal_handlers();
bool stop_requested();
void request_stop();  // for tests and for tools that end on their own terms
void reset_stop();    // for tests

}  // namespace sslkit
