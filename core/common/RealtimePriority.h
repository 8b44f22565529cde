#pragma once
// Real-time (SCHED_FIFO) priority for a thread, where the user has the right to it
// (RLIMIT_RTPRIO from an "rtprio" line in /etc/security/limits.conf, or CAP_SYS_NICE).

#include <string>
#include <thread>

namespace vgr {

// Asks for SCHED_FIFO at `priority` (clamped to 1..99) for `thread`; 0 or less leaves it at
// normal priority. The answer says what the thread got, and how to grant the right when it was
// refused, for the operator to read.
std::string raiseToRealtimePriority(std::thread& thread, int priority);

}  // namespace vgr
