#include "radio/realtime.hpp"

#include <cerrno>
#include <cstring>
#include <sched.h>

namespace sslkit::radio {

std::string set_realtime_priority(int priority) {
  sched_param p{};
  p.sched_priority = priority;
  if (::sched_setscheduler(0, SCHED_FIFO, &p) != 0) return std::strerror(errno);
  return {};
}

}  // namespace sslkit::radio
