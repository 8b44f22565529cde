#include "drivers/egm/EgmDriver.h"

#include "drivers/egm/EgmGuidance.h"
#include "drivers/egm/EgmMessages.h"
#include "drivers/egm/UdpSocket.h"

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

namespace vgr::egm {

namespace {

constexpr std::size_t kLatencySamples = 4096;
constexpr std::size_t kArrivalSamples = 512;
constexpr std::int64_t kMaxPollUs = 5000;
constexpr auto kStopTimeout = std::chrono::seconds(1);
constexpr double kMovingMmS = 1.0;
constexpr double kMovingRadS = 0.01;
constexpr int kIoThreadPriority = 20;       // SCHED_FIFO, below the kernel's own threads (50)
constexpr double kVelocitySmoothing = 0.5;  // weight of the newest finite difference

}  // namespace

struct EgmDriver::Shared {
    EgmSettings settings;
    Clock clock;
    sockaddr_in controller{};
    std::optional<UdpSocket> socket;

    std::atomic<bool> quit{false};
    std::atomic<bool> enabled{false};
    std::atomic<int> running{0};
    std::mutex doneMutex;
    std::condition_variable done;

    mutable std::mutex commandMutex;  // held only to copy a command in or out
    std::optional<TimedCommand> command;

    mutable std::mutex stateMutex;  // the I/O thread's published view
    RobotState state;
    RobotReport report;
    bool haveReport = false;
    double lastMessageS = -1.0;
    double lastValidS = -1.0;  // driver clock of the newest valid message
    std::string peer;
    Counters counters;
    bool realtimePriority = false;
    std::array<double, kLatencySamples> latencies{};
    std::size_t latencyCount = 0;
    std::array<double, kArrivalSamples> arrivals{};  // driver clock, valid newest messages
    std::size_t arrivalCount = 0;

    std::mutex handlerMutex;
    std::function<void(const std::string&)> handler;

    void report_(const std::string& message) {
        std::function<void(const std::string&)> h;
        {
            std::lock_guard lock(handlerMutex);
            h = handler;
        }
        if (h) h(message);
    }

    // Whether the newest valid message is older than the link timeout; stateMutex held.
    bool linkTimedOut(double now) const {
        return lastValidS >= 0.0 && now - lastValidS > settings.linkTimeoutS;
    }
};

EgmDriver::EgmDriver(EgmSettings settings, Clock clock)
    : settings_(std::move(settings)), shared_(std::make_shared<Shared>()) {
    shared_->settings = settings_;
    shared_->clock = std::move(clock);
}

EgmDriver::~EgmDriver() { disconnect(); }

Status EgmDriver::connect() {
    if (worker_.joinable()) return Status::success();
    if (Status v = validate(settings_); !v) return v;
    if (shared_->running.load() != 0)
        return Status::failure("EGM: the previous I/O thread has not ended yet");
    auto controller = resolveIpv4(settings_.controllerHost, 0);
    if (!controller) return Status::failure("EGM controller: " + controller.error());
    auto socket = UdpSocket::bind(settings_.bindHost, settings_.port);
    if (!socket) return Status::failure("EGM: " + socket.error());
    shared_->controller = controller.value();
    shared_->socket.emplace(std::move(socket).value());
    shared_->quit = false;
    {
        std::lock_guard lock(shared_->stateMutex);
        shared_->state = RobotState{};
        shared_->haveReport = false;
        shared_->lastMessageS = -1.0;
        shared_->lastValidS = -1.0;
    }
    shared_->running = 1;
    worker_ = std::thread([s = shared_] { run(s); });
    return Status::success();
}

void EgmDriver::disconnect() {
    if (!worker_.joinable()) return;
    shared_->enabled = false;
    shared_->quit = true;
    bool ended;
    {
        std::unique_lock lock(shared_->doneMutex);
        ended = shared_->done.wait_for(lock, kStopTimeout,
                                       [&] { return shared_->running.load() == 0; });
    }
    if (ended) {
        worker_.join();
        shared_->socket.reset();
    } else {
        worker_.detach();  // it holds the shared state, so nothing dangles
        shared_->report_("EGM: the I/O thread did not stop within 1 s");
    }
    std::lock_guard lock(shared_->stateMutex);
    shared_->state.mode = RobotMode::Disconnected;
    shared_->state.linkHealthy = false;
    shared_->state.enabled = false;
}

Status EgmDriver::setEnabled(bool enabled) {
    if (!worker_.joinable()) return Status::failure("EGM: not connected; call connect() first");
    if (!enabled) {
        std::lock_guard lock(shared_->commandMutex);
        shared_->command.reset();
    }
    shared_->enabled = enabled;
    return Status::success();
}

Status EgmDriver::send(const RobotCommand& command) {
    if (!isFinite(command.targetToolInBase) || !command.velocityFeedForward.allFinite() ||
        !std::isfinite(command.timestampS))
        return Status::failure(
            "EGM: command rejected: the target pose or its feed-forward "
            "velocity is not finite");
    if (!worker_.joinable()) return Status::failure("EGM: command rejected: not connected");
    if (!shared_->enabled) return Status::failure("EGM: command rejected: motion is disabled");
    const double now = shared_->clock();
    {
        std::lock_guard lock(shared_->stateMutex);
        if (!shared_->state.linkHealthy || shared_->linkTimedOut(now))
            return Status::failure("EGM: command rejected: no link to the controller");
    }
    std::lock_guard lock(shared_->commandMutex);
    shared_->command = TimedCommand{command, now};
    return Status::success();
}

void EgmDriver::stopNow() {
    shared_->enabled = false;
    std::lock_guard lock(shared_->commandMutex);
    shared_->command.reset();
}

RobotState EgmDriver::state() const {
    const double now = shared_->clock();
    std::lock_guard lock(shared_->stateMutex);
    RobotState s = shared_->state;
    s.enabled = s.enabled && shared_->enabled.load();
    // The I/O thread acts on a lost link when it next wakes; a reader is told from the age of
    // the newest message, so a late wake-up never shows a dead link as healthy.
    if (s.linkHealthy && shared_->linkTimedOut(now)) {
        s.linkHealthy = false;
        s.enabled = false;
        s.mode = RobotMode::Disconnected;
        s.toolVelocity.setZero();
    }
    return s;
}

RobotLinkStatus EgmDriver::linkStatus() const {
    RobotLinkStatus l;
    l.protocol = "EGM";
    l.motionName = "EGM";
    l.programName = "RAPID";
    std::array<double, kArrivalSamples> arrivals;
    std::size_t arrivalCount;
    std::vector<double> latencies;
    const double now = shared_->clock();
    {
        std::lock_guard lock(shared_->stateMutex);
        l.peer = shared_->peer.empty() ? settings_.controllerHost + " (waiting on port " +
                                             std::to_string(settings_.port) + ")"
                                       : shared_->peer;
        if (shared_->haveReport) {
            l.motors = toString(shared_->report.motors);
            l.motion = toString(shared_->report.motion);
            l.program = toString(shared_->report.program);
        }
        if (shared_->lastMessageS >= 0.0)
            l.sinceLastMessageMs = std::max(0.0, 1000.0 * (now - shared_->lastMessageS));
        arrivals = shared_->arrivals;
        arrivalCount = shared_->arrivalCount;
        const std::size_t n = std::min(shared_->latencyCount, kLatencySamples);
        latencies.assign(shared_->latencies.begin(), shared_->latencies.begin() + n);
        l.rejectedDatagrams =
            shared_->counters.malformed + shared_->counters.oversized + shared_->counters.strangers;
    }
    // Rate and interval jitter over the last second of arrivals.
    std::vector<double> times;
    for (std::size_t i = 0; i < std::min(arrivalCount, kArrivalSamples); ++i) {
        const double t = arrivals[(arrivalCount - 1 - i) % kArrivalSamples];
        if (now - t > 1.0) break;
        times.push_back(t);
    }
    if (times.size() >= 3) {
        std::reverse(times.begin(), times.end());
        l.messageRateHz = static_cast<double>(times.size() - 1) / (times.back() - times.front());
        double sum = 0.0, sum2 = 0.0;
        for (std::size_t i = 1; i < times.size(); ++i) {
            const double d = 1000.0 * (times[i] - times[i - 1]);
            sum += d;
            sum2 += d * d;
        }
        const double n = static_cast<double>(times.size() - 1);
        l.intervalJitterMs = std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
    }
    if (!latencies.empty()) {
        std::sort(latencies.begin(), latencies.end());
        auto q = [&](double p) {
            return latencies[std::min(latencies.size() - 1,
                                      static_cast<std::size_t>(p * latencies.size()))];
        };
        l.replyP50Ms = q(0.50);
        l.replyP99Ms = q(0.99);
    }
    return l;
}

std::string EgmDriver::describe() const {
    return "ABB EGM robot (controller " + settings_.controllerHost + ", UDP port " +
           std::to_string(settings_.port) + ", link timeout " +
           std::to_string(static_cast<int>(std::lround(settings_.linkTimeoutS * 1000.0))) + " ms)";
}

void EgmDriver::setErrorHandler(std::function<void(const std::string&)> handler) {
    std::lock_guard lock(shared_->handlerMutex);
    shared_->handler = std::move(handler);
}

EgmDriver::Counters EgmDriver::counters() const {
    std::lock_guard lock(shared_->stateMutex);
    Counters c = shared_->counters;
    c.realtimePriority = shared_->realtimePriority;
    return c;
}

std::vector<double> EgmDriver::replyLatenciesMs() const {
    std::lock_guard lock(shared_->stateMutex);
    const std::size_t n = std::min(shared_->latencyCount, kLatencySamples);
    return std::vector<double>(shared_->latencies.begin(), shared_->latencies.begin() + n);
}

std::uint16_t EgmDriver::localPort() const {
    return shared_->socket ? shared_->socket->localPort() : 0;
}

// ---- the I/O thread ---------------------------------------------------------------------------

void EgmDriver::run(std::shared_ptr<Shared> s) {
    // The answer is due within a millisecond whatever else the machine does: ask for a
    // real-time priority, and run without one where that is not allowed.
    sched_param priority{};
    priority.sched_priority = kIoThreadPriority;
    const bool realtime = pthread_setschedparam(pthread_self(), SCHED_FIFO, &priority) == 0;
    {
        std::lock_guard lock(s->stateMutex);
        s->realtimePriority = realtime;
    }
    EgmGuidance guidance(s->settings);
    std::array<std::uint8_t, kMaxDatagramBytes> in{};
    std::array<std::uint8_t, kMaxDatagramBytes> out{};
    double lastValidS = -1.0;
    double lastFeedbackClockS = -1.0;
    Pose lastFeedback = Pose::Identity();
    Vector6d velocity = Vector6d::Zero();
    bool lossReported = false;
    bool wasGuidable = false;
    std::string lastProblem;
    double lastProblemReportS = -1e9;

    while (!s->quit.load()) {
        // Wake in time to call a lost link within its timeout.
        std::int64_t waitUs = kMaxPollUs;
        if (guidance.inSession()) {
            const double left = lastValidS + s->settings.linkTimeoutS - s->clock();
            waitUs = std::clamp(static_cast<std::int64_t>(std::ceil(left * 1e6)) + 10,
                                std::int64_t{0}, kMaxPollUs);
        }
        const auto datagram = s->socket->receive(in, waitUs);
        const double now = s->clock();
        if (datagram) {
            std::string problem;
            std::optional<RobotReport> report;
            if (!sameHost(datagram->from, s->controller)) {
                std::lock_guard lock(s->stateMutex);
                ++s->counters.datagrams;
                ++s->counters.strangers;
            } else if (datagram->truncated) {
                std::lock_guard lock(s->stateMutex);
                ++s->counters.datagrams;
                ++s->counters.oversized;
                problem = "EGM: a datagram from the controller is larger than " +
                          std::to_string(kMaxDatagramBytes) + " bytes; ignored";
            } else {
                auto decoded = decodeRobotReport({in.data(), datagram->size});
                std::lock_guard lock(s->stateMutex);
                ++s->counters.datagrams;
                if (decoded) {
                    report = decoded.value();
                } else {
                    ++s->counters.malformed;
                    problem = "EGM: ignored a message from " + toString(datagram->from) + ": " +
                              decoded.error();
                }
            }
            if (report) {
                std::optional<TimedCommand> command;
                {
                    std::lock_guard lock(s->commandMutex);
                    command = s->command;
                }
                const bool enabled = s->enabled.load();
                const EgmGuidance::Decision d = guidance.onReport(*report, now, command, enabled);
                bool sent = false;
                if (d.answer) {
                    const std::size_t n = encodeSensorCorrection(d.reply, out);
                    sent = n > 0 && s->socket->sendTo({out.data(), n}, datagram->from);
                }
                const double latencyMs =
                    1e-6 * static_cast<double>(realtimeNs() - datagram->receivedNs);
                if (d.kind == EgmGuidance::Kind::Newest) {
                    // Velocity from successive feedback poses, on the controller's clock when
                    // it sends one.
                    const double t = report->feedbackClockS ? *report->feedbackClockS : now;
                    if (!d.newSession && lastFeedbackClockS >= 0.0 && t > lastFeedbackClockS) {
                        const double dt = t - lastFeedbackClockS;
                        Vector6d v;
                        v.head<3>() =
                            (report->feedback.translation() - lastFeedback.translation()) / dt;
                        const Eigen::AngleAxisd r(report->feedback.linear() *
                                                  lastFeedback.linear().transpose());
                        v.tail<3>() = r.axis() * (r.angle() / dt);
                        if (v.allFinite())
                            velocity =
                                kVelocitySmoothing * v + (1.0 - kVelocitySmoothing) * velocity;
                    } else if (d.newSession) {
                        velocity.setZero();
                    }
                    lastFeedbackClockS = t;
                    lastFeedback = report->feedback;
                }
                lastValidS = now;
                lossReported = false;
                std::lock_guard lock(s->stateMutex);
                s->lastValidS = now;
                Counters& c = s->counters;
                if (d.newSession) ++c.sessions;
                if (d.kind == EgmGuidance::Kind::Duplicate) ++c.duplicates;
                if (d.kind == EgmGuidance::Kind::Late) ++c.late;
                if (d.kind == EgmGuidance::Kind::TooOld) ++c.tooOld;
                if (d.answer && !sent) ++c.sendFailures;
                if (sent) {
                    ++c.answered;
                    if (d.guiding) ++c.guided;
                    if (d.clamped) ++c.clamped;
                    s->latencies[s->latencyCount++ % kLatencySamples] = latencyMs;
                }
                c.seqnoGaps = guidance.seqnoGaps();
                c.resyncs = guidance.resyncs();
                s->lastMessageS = now;
                s->peer = toString(datagram->from);
                if (d.kind == EgmGuidance::Kind::Newest) {
                    s->report = *report;
                    s->haveReport = true;
                    s->arrivals[s->arrivalCount++ % kArrivalSamples] = now;
                    RobotState& st = s->state;
                    st.timestampS = now;
                    st.toolInBase = report->feedback;
                    st.toolVelocity = velocity;
                    const bool guidable =
                        report->motors == MotorState::On && report->motion == MotionState::Running;
                    // Motors off, EGM or RAPID stopped under guidance: the operator starts
                    // again (setEnabled) before anything moves, as after a lost link.
                    if (wasGuidable && !guidable) s->enabled = false;
                    wasGuidable = guidable;
                    st.linkHealthy = true;
                    st.enabled = guidable;
                    st.mode = !guidable ? RobotMode::Fault
                              : (velocity.head<3>().norm() > kMovingMmS ||
                                 velocity.tail<3>().norm() > kMovingRadS)
                                  ? RobotMode::Moving
                                  : RobotMode::Idle;
                    st.clampedCommands = c.clamped;
                }
            }
            // One message per kind of problem, at most one a second: a flood of bad datagrams
            // must not flood the operator.
            if (!problem.empty() && problem != lastProblem && now - lastProblemReportS >= 1.0) {
                s->report_(problem);
                lastProblem = problem;
                lastProblemReportS = now;
            }
        }
        if (guidance.inSession() && now - lastValidS > s->settings.linkTimeoutS) {
            guidance.linkLost();
            s->enabled = false;  // nothing moves until the operator starts again
            wasGuidable = false;
            {
                std::lock_guard lock(s->commandMutex);
                s->command.reset();
            }
            {
                std::lock_guard lock(s->stateMutex);
                ++s->counters.linkLosses;
                s->state.mode = RobotMode::Disconnected;
                s->state.linkHealthy = false;
                s->state.enabled = false;
                s->state.toolVelocity.setZero();
            }
            if (!lossReported)
                s->report_("EGM: no message from the controller for " +
                           std::to_string(static_cast<int>(s->settings.linkTimeoutS * 1000.0)) +
                           " ms: link lost, the robot holds");
            lossReported = true;
        }
    }
    {
        std::lock_guard lock(s->doneMutex);
        s->running = 0;
    }
    s->done.notify_all();
}

}  // namespace vgr::egm
