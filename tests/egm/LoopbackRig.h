#pragma once
// The EGM driver and the virtual controller on real loopback UDP sockets, with a stand-in for
// the control thread that sends a moving target at 100 Hz. For the loopback and fault tests.

#include "drivers/egm/EgmDriver.h"
#include "drivers/egm/sim/VirtualController.h"

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace vgr::egm::test {

double steadyS();

struct RigOptions {
    FaultSettings toSensor;
    FaultSettings toController;
    double strangerRate = 0.0;
    double linkTimeoutS = 0.050;
    double convergenceMm = 0.0, convergenceRad = 0.0, condTimeS = 0.0;
    std::uint64_t seed = 1;
};

class LoopbackRig {
  public:
    explicit LoopbackRig(const RigOptions& options = {});
    ~LoopbackRig();

    EgmDriver& driver() { return *driver_; }
    VirtualController& controller() { return *controller_; }
    const Pose& startPose() const { return start_; }

    // The commanded target at time t (driver clock): a 50 mm, 2 s sine along x from the start.
    Pose targetAt(double t) const;
    void startCommanding();
    void stopCommanding();  // returns once the command thread sent its last command
    bool commanding() const { return commanding_; }
    double commandingSinceS() const { return commandingSinceS_; }

    // Every command the driver accepted: its time stamp (driver clock), the arrival of the
    // newest message the driver had taken before it was stamped, and how many answers the
    // driver had then sent without a command. Recovery is judged from these, not from the
    // command thread's own lateness.
    struct AcceptedSend {
        double sentS;
        double newestArrivalS;
        std::uint64_t unguidedAnswers;
    };
    std::vector<AcceptedSend> acceptedSends() const;

    // Waits (polling every ms, up to `timeoutS`) until `done` holds; the time it took, or -1.
    static double waitFor(const std::function<bool()>& done, double timeoutS);

  private:
    Pose start_;
    std::unique_ptr<EgmDriver> driver_;
    std::unique_ptr<VirtualController> controller_;
    std::atomic<bool> commanding_{false};
    std::atomic<bool> quit_{false};
    std::atomic<double> commandingSinceS_{0.0};
    mutable std::mutex acceptedMutex_;
    std::vector<AcceptedSend> accepted_;
    std::thread commandThread_;
};

}  // namespace vgr::egm::test
