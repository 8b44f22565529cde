#include "LoopbackRig.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vgr::egm::test {

double steadyS() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

LoopbackRig::LoopbackRig(const RigOptions& o) {
    start_ = poseFromXyzRpy(400.0, 50.0, 700.0, std::numbers::pi, 0.0, 0.2);
    EgmSettings es;
    es.controllerHost = "127.0.0.1";
    es.bindHost = "127.0.0.1";
    es.port = 0;  // any free port: tests run side by side
    es.linkTimeoutS = o.linkTimeoutS;
    driver_ = std::make_unique<EgmDriver>(es, steadyS);
    if (Status s = driver_->connect(); !s) throw std::runtime_error(s.message());
    if (Status s = driver_->setEnabled(true); !s) throw std::runtime_error(s.message());

    VirtualControllerSettings vs;
    vs.sensorPort = driver_->localPort();
    vs.robot.initialToolInBase = start_;
    vs.toSensor = o.toSensor;
    vs.toController = o.toController;
    vs.strangerRate = o.strangerRate;
    vs.convergenceMm = o.convergenceMm;
    vs.convergenceRad = o.convergenceRad;
    vs.condTimeS = o.condTimeS;
    vs.seed = o.seed;
    controller_ = std::make_unique<VirtualController>(vs);
    if (Status s = controller_->start(); !s) throw std::runtime_error(s.message());

    commandThread_ = std::thread([this] {
        auto next = std::chrono::steady_clock::now();
        while (!quit_) {
            if (commanding_) {
                RobotCommand c;
                const double newestArrivalS = driver_->state().timestampS;
                c.timestampS = steadyS();
                c.targetToolInBase = targetAt(c.timestampS);
                const double w = 2.0 * std::numbers::pi / 2.0;
                c.velocityFeedForward.setZero();
                c.velocityFeedForward[0] =
                    50.0 * w * std::cos(w * (c.timestampS - commandingSinceS_));
                // Refused while disabled or without a link: that is tested.
                if (driver_->send(c)) {
                    const auto k = driver_->counters();
                    std::lock_guard lock(acceptedMutex_);
                    accepted_.push_back({c.timestampS, newestArrivalS, k.answered - k.guided});
                }
            }
            next += std::chrono::milliseconds(10);
            std::this_thread::sleep_until(next);
        }
    });
}

LoopbackRig::~LoopbackRig() {
    quit_ = true;
    commandThread_.join();
    controller_->stop();
    driver_->disconnect();
}

std::vector<LoopbackRig::AcceptedSend> LoopbackRig::acceptedSends() const {
    std::lock_guard lock(acceptedMutex_);
    return accepted_;
}

Pose LoopbackRig::targetAt(double t) const {
    Pose p = start_;
    p.translation().x() +=
        50.0 * std::sin(2.0 * std::numbers::pi / 2.0 * (t - commandingSinceS_.load()));
    return p;
}

void LoopbackRig::startCommanding() {
    commandingSinceS_ = steadyS();
    commanding_ = true;
}

void LoopbackRig::stopCommanding() {
    commanding_ = false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // one command period and more
}

double LoopbackRig::waitFor(const std::function<bool()>& done, double timeoutS) {
    const double t0 = steadyS();
    while (steadyS() - t0 < timeoutS) {
        if (done()) return steadyS() - t0;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return -1.0;
}

}  // namespace vgr::egm::test
