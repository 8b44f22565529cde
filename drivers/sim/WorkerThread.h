#pragma once
// One helper thread kept for its owner's lifetime, that runs one job at a time while the owner
// does its own share, instead of a thread started and joined for every job. The hand-over is a
// mutex and condition variables, which the thread sanitizer sees (it cannot see the
// synchronisation inside OpenCV's TBB pool, so cv::parallel_for_ would report every row).

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace vgr::sim {

class WorkerThread {
  public:
    WorkerThread();
    ~WorkerThread();  // waits for a running job, then ends the thread
    WorkerThread(const WorkerThread&) = delete;
    WorkerThread& operator=(const WorkerThread&) = delete;

    // Starts `job` on the helper thread. `job` must stay alive until wait() returns; one job
    // at a time (start, then wait, from one owner thread).
    void start(const std::function<void()>& job);
    // Returns when the job has finished; everything it wrote is visible to the caller.
    void wait();

  private:
    void loop();

    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    const std::function<void()>* job_ = nullptr;  // set: a job to run or running
    bool stop_ = false;
    std::thread thread_;  // last: starts after the state above exists
};

}  // namespace vgr::sim
