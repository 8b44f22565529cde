// vgr-egm-bench: the EGM driver's reply latency (EgmRobot received, kernel time stamp, to
// EgmSensor sent) against a bare echo on the same loopback, with the same socket class, the same
// virtual controller sending at 250 Hz and the same real-time priority request. The echo is the
// floor the machine allows; the driver's figure minus it is what decoding, guidance and encoding
// cost. A benchmark, not a test: shared machines are noisy, so both rows run in the same
// invocation, one after the other.

#include "drivers/egm/UdpSocket.h"

#include "LoopbackRig.h"
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace vgr;
using namespace vgr::egm;
using namespace vgr::egm::test;

namespace {

struct Row {
    std::string name;
    std::vector<double> latenciesMs;
    std::uint64_t sent = 0;
};

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

void requestRealtime() {
    sched_param priority{};
    priority.sched_priority = 20;  // as the driver's I/O thread
    pthread_setschedparam(pthread_self(), SCHED_FIFO, &priority);
}

Row driverRow(double seconds) {
    LoopbackRig rig;
    LoopbackRig::waitFor([&] { return rig.driver().state().linkHealthy; }, 2.0);
    rig.startCommanding();
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    rig.stopCommanding();
    return {"EGM driver (decode, guide, encode)", rig.driver().replyLatenciesMs(),
            rig.controller().snapshot().sent};
}

Row echoRow(double seconds) {
    auto socket = UdpSocket::bind("127.0.0.1", 0);
    if (!socket) {
        std::fprintf(stderr, "vgr-egm-bench: %s\n", socket.error().c_str());
        std::exit(3);
    }
    std::atomic<bool> quit{false};
    std::vector<double> latencies;
    std::thread echo([&] {
        requestRealtime();
        std::array<std::uint8_t, 1400> buffer{};
        while (!quit) {
            const auto d = socket.value().receive(buffer, 5000);
            if (!d || d->truncated) continue;
            socket.value().sendTo({buffer.data(), d->size}, d->from);
            latencies.push_back(1e-6 * static_cast<double>(realtimeNs() - d->receivedNs));
        }
    });
    VirtualControllerSettings vs;
    vs.sensorPort = socket.value().localPort();
    VirtualController controller(vs);
    if (Status s = controller.start(); !s) {
        std::fprintf(stderr, "vgr-egm-bench: %s\n", s.message().c_str());
        std::exit(3);
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    const std::uint64_t sent = controller.snapshot().sent;
    controller.stop();
    quit = true;
    echo.join();
    return {"bare echo (floor)", latencies, sent};
}

}  // namespace

int main(int argc, char** argv) {
    double seconds = 10.0;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--seconds" && i + 1 < argc) {
            seconds = std::atof(argv[++i]);
            if (!(seconds >= 1.0 && seconds <= 600.0)) {
                std::fprintf(stderr, "vgr-egm-bench: --seconds must be between 1 and 600\n");
                return 2;
            }
        } else {
            std::fprintf(stderr, "usage: vgr-egm-bench [--seconds S]  (default 10 per row)\n");
            return a == "--help" ? 0 : 2;
        }
    }
    const std::vector<Row> rows = {echoRow(seconds), driverRow(seconds)};
    std::printf("| path | messages | answered | p50 ms | p99 ms | p99.9 ms | max ms |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows) {
        if (r.latenciesMs.empty()) {
            std::printf("| %s | %llu | 0 | | | | |\n", r.name.c_str(),
                        static_cast<unsigned long long>(r.sent));
            continue;
        }
        std::printf("| %s | %llu | %zu | %.3f | %.3f | %.3f | %.3f |\n", r.name.c_str(),
                    static_cast<unsigned long long>(r.sent), r.latenciesMs.size(),
                    percentile(r.latenciesMs, 0.5), percentile(r.latenciesMs, 0.99),
                    percentile(r.latenciesMs, 0.999),
                    *std::max_element(r.latenciesMs.begin(), r.latenciesMs.end()));
    }
    return 0;
}
