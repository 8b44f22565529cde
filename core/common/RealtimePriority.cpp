#include "core/common/RealtimePriority.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cstring>

namespace vgr {

std::string raiseToRealtimePriority(std::thread& thread, int priority) {
    if (priority <= 0) return "normal priority";
    sched_param param{};
    param.sched_priority = std::clamp(priority, sched_get_priority_min(SCHED_FIFO),
                                      sched_get_priority_max(SCHED_FIFO));
    const int error = pthread_setschedparam(thread.native_handle(), SCHED_FIFO, &param);
    if (error == 0) return "real-time priority " + std::to_string(param.sched_priority);
    return "normal priority: real-time priority " + std::to_string(param.sched_priority) +
           " refused (" + std::strerror(error) +
           "); grant it with an 'rtprio' line in /etc/security/limits.conf (README)";
}

}  // namespace vgr
