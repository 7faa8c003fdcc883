#pragma once
// Optional real-time scheduling for the send loop: on a loaded team PC (vision, planner,
// GUI) the normal scheduler can delay a wake-up by milliseconds, which shows as command
// latency and jitter on the radio. SCHED_FIFO puts the loop ahead of normal processes; it
// never spins (it sleeps in ppoll), so it cannot starve the machine.
#include <string>

namespace sslkit::radio {

// Switches the calling thread to SCHED_FIFO at `priority` (1..99). Returns an empty string
// on success, else why not (e.g. missing CAP_SYS_NICE / RLIMIT_RTPRIO).
std::string set_realtime_priority(int priority);

}  // namespace sslkit::radio
