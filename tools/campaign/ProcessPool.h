#pragma once
// Runs child processes a few at a time (the headless runs of a campaign: one per core), each
// with its output in files and a wall-clock limit, and tells the caller as each one ends.

#include <functional>
#include <string>
#include <vector>

namespace vgr::campaign {

struct ProcessJob {
    std::vector<std::string> argv;  // argv[0] is the executable's path
    std::string stdoutPath, stderrPath;
    double timeoutS = 600.0;
};

struct ProcessResult {
    int exitCode = -1;  // -1: did not start, was killed or ended on a signal
    bool timedOut = false;
    double wallS = 0.0;
    std::string problem;  // why it did not start or end normally
};

// Runs every job, at most `parallel` at once, in order of the list; `onDone(index, result)` is
// called on the caller's thread as each ends.
void runProcesses(const std::vector<ProcessJob>& jobs, int parallel,
                  const std::function<void(std::size_t, const ProcessResult&)>& onDone);

}  // namespace vgr::campaign
