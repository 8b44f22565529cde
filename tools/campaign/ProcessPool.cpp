#include "tools/campaign/ProcessPool.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <thread>

extern char** environ;

namespace vgr::campaign {

namespace {

using Clock = std::chrono::steady_clock;

struct Running {
    std::size_t index = 0;
    Clock::time_point started;
    bool killed = false;
};

// Starts one job; the child's pid, or -1 with the reason in `problem`.
pid_t spawn(const ProcessJob& job, std::string& problem) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, job.stdoutPath.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, job.stderrPath.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> argv;
    for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        problem = "cannot start " + job.argv[0] + ": " + std::strerror(rc);
        return -1;
    }
    return pid;
}

}  // namespace

void runProcesses(const std::vector<ProcessJob>& jobs, int parallel,
                  const std::function<void(std::size_t, const ProcessResult&)>& onDone) {
    std::map<pid_t, Running> running;
    std::size_t next = 0;
    while (next < jobs.size() || !running.empty()) {
        while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
            ProcessResult failed;
            const pid_t pid = spawn(jobs[next], failed.problem);
            if (pid < 0) {
                onDone(next, failed);
            } else {
                running[pid] = Running{next, Clock::now(), false};
            }
            ++next;
        }
        int status = 0;
        const pid_t done = waitpid(-1, &status, WNOHANG);
        if (done > 0 && running.count(done) != 0) {
            const Running r = running[done];
            running.erase(done);
            ProcessResult result;
            result.wallS = std::chrono::duration<double>(Clock::now() - r.started).count();
            result.timedOut = r.killed;
            if (WIFEXITED(status) && !r.killed) {
                result.exitCode = WEXITSTATUS(status);
            } else if (r.killed) {
                result.problem =
                    "killed after " + std::to_string(jobs[r.index].timeoutS) + " s of wall time";
            } else if (WIFSIGNALED(status)) {
                result.problem = std::string("ended on signal ") + strsignal(WTERMSIG(status));
            }
            onDone(r.index, result);
            continue;
        }
        if (done < 0 && errno != EINTR && errno != ECHILD) break;
        // A run past its limit is stopped: only this pool's own children, by their id.
        for (auto& [pid, r] : running) {
            const double age = std::chrono::duration<double>(Clock::now() - r.started).count();
            if (!r.killed && age > jobs[r.index].timeoutS) {
                kill(pid, SIGKILL);
                r.killed = true;
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

}  // namespace vgr::campaign
