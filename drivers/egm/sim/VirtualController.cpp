#include "drivers/egm/sim/VirtualController.h"

#include "drivers/egm/UdpSocket.h"
#include "drivers/egm/sim/MalformedReports.h"
#include "drivers/sim/RobotDynamics.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <random>

namespace vgr::egm {

namespace {

constexpr double kStepS = 0.001;  // arm dynamics substep, as in the simulated cell
constexpr auto kStopTimeout = std::chrono::seconds(2);
// Targets that differ from the feedback by less than these are holds, not motion.
constexpr double kHoldToleranceMm = 1.0;
constexpr double kHoldToleranceRad = 0.01;
// Answers in flight when the state changes are not the sensor's fault.
constexpr double kStateChangeGraceS = 0.020;

}  // namespace

struct VirtualController::Impl {
    explicit Impl(VirtualControllerSettings s)
        : settings(std::move(s)),
          dynamics(settings.robot),
          toSensor(settings.toSensor, settings.seed * 2 + 1),
          toController(settings.toController, settings.seed * 2 + 2),
          rng(settings.seed) {}

    VirtualControllerSettings settings;
    std::optional<UdpSocket> socket;
    std::optional<UdpSocket> stranger;
    sockaddr_in sensor{};

    std::atomic<bool> quit{false};
    std::atomic<bool> motorsOn{true};
    std::atomic<bool> egmRunning{true};
    std::atomic<bool> rapidRunning{true};
    std::atomic<bool> sending{true};
    std::atomic<int> running{0};
    std::mutex doneMutex;
    std::condition_variable done;
    std::chrono::steady_clock::time_point epoch;

    mutable std::mutex mutex;  // guards everything below
    sim::RobotDynamics dynamics;
    Snapshot snap;
    double simS = 0.0;  // dynamics stepped to here
    double stateChangedS = 0.0;
    double convergedSinceS = -1.0;
    bool convergenceStopped = false;

    FaultyChannel toSensor;      // controller thread only
    FaultyChannel toController;  // controller thread only
    std::mt19937_64 rng;         // controller thread only

    double now() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch).count();
    }
    void markStateChange() {
        std::lock_guard lock(mutex);
        stateChangedS = now();
        convergedSinceS = -1.0;
        if (egmRunning && rapidRunning) convergenceStopped = false;
    }
    bool guidableLocked() const {
        return motorsOn && egmRunning && rapidRunning && !convergenceStopped;
    }
    void apply(std::span<const std::uint8_t> bytes, double t);
    RobotReport reportLocked(double t);
    void loop();
};

void VirtualController::Impl::apply(std::span<const std::uint8_t> bytes, double t) {
    auto c = decodeSensorCorrection(bytes);
    std::lock_guard lock(mutex);
    ++snap.received;
    if (!c) {
        ++snap.invalid;
        return;
    }
    const sim::RobotModel& m = settings.robot;
    const Pose& target = c->target;
    if (!guidableLocked()) {
        const Pose& here = dynamics.pose();
        const bool moves = (target.translation() - here.translation()).norm() > kHoldToleranceMm ||
                           Eigen::AngleAxisd(target.linear() * here.linear().transpose()).angle() >
                               kHoldToleranceRad;
        if (moves && t - stateChangedS > kStateChangeGraceS) ++snap.whileNotGuidable;
        return;
    }
    const Eigen::Vector3d p = target.translation();
    const bool outside = (p.array() < m.workspaceMinMm.array() - 1e-6).any() ||
                         (p.array() > m.workspaceMaxMm.array() + 1e-6).any() ||
                         c->speed.head<3>().norm() > m.maxLinearSpeedMmS + 1e-6 ||
                         c->speed.tail<3>().norm() > m.maxAngularSpeedRadS + 1e-6;
    if (outside) ++snap.outsideLimits;
    RobotCommand command;
    command.timestampS = t;
    command.targetToolInBase = target;
    command.velocityFeedForward = c->speed;
    if (dynamics.submit(command, t).status.ok()) {
        ++snap.applied;
        snap.lastTarget = target;
        snap.haveTarget = true;
    }
}

RobotReport VirtualController::Impl::reportLocked(double t) {
    RobotReport r;
    r.seqno = ++snap.seqno;
    r.timeMs = static_cast<std::uint32_t>(t * 1000.0);
    r.feedback = dynamics.pose();
    r.feedbackClockS = t;
    r.motors = motorsOn ? MotorState::On : MotorState::Off;
    r.program = rapidRunning ? ProgramState::Running : ProgramState::Stopped;
    r.motion = egmRunning && rapidRunning && !convergenceStopped ? MotionState::Running
                                                                 : MotionState::Stopped;
    r.convergenceMet = convergenceStopped;
    return r;
}

void VirtualController::Impl::loop() {
    // A controller's EGM task is hard real time; ask for a real-time priority so that a loaded
    // machine does not stretch the 4 ms period into a lost link, and run without where not
    // allowed.
    sched_param priority{};
    priority.sched_priority = 20;
    pthread_setschedparam(pthread_self(), SCHED_FIFO, &priority);
    std::array<std::uint8_t, 65536> in{};
    std::array<std::uint8_t, kMaxDatagramBytes> out{};
    const double period = settings.sampleRateS;
    double nextSend = now();
    bool wasSending = true;
    auto sendToSensor = [&](std::span<const std::uint8_t> b) { socket->sendTo(b, sensor); };
    auto applyNow = [&](std::span<const std::uint8_t> b) { apply(b, now()); };

    while (!quit.load()) {
        double t = now();
        while (auto d = socket->receive(in, 0)) {
            if (!sameHost(d->from, sensor) || d->truncated) continue;
            toController.submit({in.data(), d->size}, t);
        }
        toController.release(t, applyNow);

        {
            std::lock_guard lock(mutex);
            if (!motorsOn) dynamics.brake();
            while (simS + kStepS <= t) {
                dynamics.step(simS, kStepS);
                simS += kStepS;
            }
            snap.timeS = t;
            snap.pose = dynamics.pose();
            snap.velocity = dynamics.velocity();
            // \CondTime: held within the convergence band of the target this long ends EGM.
            if (settings.condTimeS > 0.0 && snap.haveTarget && guidableLocked()) {
                const bool within =
                    (snap.lastTarget.translation() - snap.pose.translation()).norm() <=
                        settings.convergenceMm &&
                    Eigen::AngleAxisd(snap.lastTarget.linear() * snap.pose.linear().transpose())
                            .angle() <= settings.convergenceRad;
                if (!within)
                    convergedSinceS = -1.0;
                else if (convergedSinceS < 0.0)
                    convergedSinceS = t;
                else if (t - convergedSinceS >= settings.condTimeS) {
                    convergenceStopped = true;
                    stateChangedS = t;
                }
            }
        }

        if (t >= nextSend) {
            const bool on = sending.load();
            if (on && !wasSending) {
                // A restarted controller numbers its messages afresh.
                std::lock_guard lock(mutex);
                snap.seqno = static_cast<std::uint32_t>(rng()) | 1u;
                snap.resumedAtS = t;
            }
            wasSending = on;
            if (on) {
                RobotReport r;
                {
                    std::lock_guard lock(mutex);
                    r = reportLocked(t);
                    ++snap.sent;
                    snap.lastSentS = t;
                }
                if (const std::size_t n = encodeRobotReport(r, out); n > 0) {
                    toSensor.submit({out.data(), n}, t, [&r] {
                        std::vector<FaultyChannel::Bytes> v;
                        for (auto& m : malformedRobotReports(r)) v.push_back(std::move(m.bytes));
                        return v;
                    });
                }
                if (stranger && settings.strangerRate > 0.0 &&
                    std::uniform_real_distribution<double>(0.0, 1.0)(rng) < settings.strangerRate) {
                    RobotReport s = r;
                    s.feedback.translation().x() += 200.0;
                    if (const std::size_t n = encodeRobotReport(s, out); n > 0) {
                        stranger->sendTo({out.data(), n}, sensor);
                        std::lock_guard lock(mutex);
                        ++snap.strangerSent;
                    }
                }
            }
            nextSend += period;
            if (nextSend < t) nextSend = t + period;  // fell behind: no burst
        }
        toSensor.release(now(), sendToSensor);

        // Wake for the next send, the next delayed datagram, or within 1 ms for answers.
        t = now();
        const double wake =
            std::min({nextSend, toSensor.nextDueS(), toController.nextDueS(), t + 0.001});
        if (wake > t) std::this_thread::sleep_for(std::chrono::duration<double>(wake - t));
    }
    {
        std::lock_guard lock(doneMutex);
        running = 0;
    }
    done.notify_all();
}

VirtualController::VirtualController(VirtualControllerSettings settings)
    : impl_(std::make_shared<Impl>(std::move(settings))) {}

VirtualController::~VirtualController() { stop(); }

Status VirtualController::start() {
    if (thread_.joinable()) return Status::success();
    auto& s = impl_->settings;
    auto sensor = resolveIpv4(s.sensorHost, s.sensorPort);
    if (!sensor) return Status::failure("virtual controller: sensor " + sensor.error());
    auto socket = UdpSocket::bind(s.bindHost, s.bindPort);
    if (!socket) return Status::failure("virtual controller: " + socket.error());
    impl_->sensor = sensor.value();
    impl_->socket.emplace(std::move(socket).value());
    if (s.strangerRate > 0.0) {
        auto stranger = UdpSocket::bind(s.strangerHost, 0);
        if (!stranger)
            return Status::failure("virtual controller: the stranger's socket: " +
                                   stranger.error());
        impl_->stranger.emplace(std::move(stranger).value());
    }
    impl_->epoch = std::chrono::steady_clock::now();
    impl_->quit = false;
    impl_->running = 1;
    thread_ = std::thread([impl = impl_] { impl->loop(); });
    return Status::success();
}

void VirtualController::stop() {
    if (!thread_.joinable()) return;
    impl_->quit = true;
    bool ended;
    {
        std::unique_lock lock(impl_->doneMutex);
        ended = impl_->done.wait_for(lock, kStopTimeout, [&] { return impl_->running == 0; });
    }
    if (ended)
        thread_.join();
    else
        thread_.detach();  // it holds the shared state
}

void VirtualController::setMotorsOn(bool on) {
    impl_->motorsOn = on;
    impl_->markStateChange();
}
void VirtualController::setEgmRunning(bool running) {
    impl_->egmRunning = running;
    impl_->markStateChange();
}
void VirtualController::setRapidRunning(bool running) {
    impl_->rapidRunning = running;
    impl_->markStateChange();
}
void VirtualController::setSending(bool sending) { impl_->sending = sending; }

VirtualController::Snapshot VirtualController::snapshot() const {
    std::lock_guard lock(impl_->mutex);
    Snapshot s = impl_->snap;
    s.motors = impl_->motorsOn ? MotorState::On : MotorState::Off;
    s.program = impl_->rapidRunning ? ProgramState::Running : ProgramState::Stopped;
    s.motion = impl_->egmRunning && impl_->rapidRunning && !impl_->convergenceStopped
                   ? MotionState::Running
                   : MotionState::Stopped;
    s.convergenceMet = impl_->convergenceStopped;
    return s;
}

double VirtualController::now() const { return impl_->now(); }

std::uint16_t VirtualController::localPort() const {
    return impl_->socket ? impl_->socket->localPort() : 0;
}

}  // namespace vgr::egm
