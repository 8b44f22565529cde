#include "drivers/sim/WorkerThread.h"

namespace vgr::sim {

WorkerThread::WorkerThread() : thread_([this] { loop(); }) {}

WorkerThread::~WorkerThread() {
    wait();
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_one();
    thread_.join();
}

void WorkerThread::start(const std::function<void()>& job) {
    {
        std::lock_guard lock(mutex_);
        job_ = &job;
    }
    wake_.notify_one();
}

void WorkerThread::wait() {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return job_ == nullptr; });
}

void WorkerThread::loop() {
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return stop_ || job_ != nullptr; });
        if (job_ == nullptr) return;  // stop, nothing left to run
        const std::function<void()>* job = job_;
        lock.unlock();
        (*job)();
        lock.lock();
        job_ = nullptr;
        done_.notify_one();
    }
}

}  // namespace vgr::sim
