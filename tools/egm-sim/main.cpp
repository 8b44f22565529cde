// vgr-egm-sim: a virtual ABB robot controller on the EGM side of the wire. It sends EgmRobot
// every 4 ms from one UDP socket to the sensor (vgr-operator --robot egm:HOST:PORT) and moves a
// simulated arm (the scene's robot: latency, speed and acceleration limits, workspace) to the
// EgmSensor targets it gets back. A script switches its states; faults can be injected.

#include "drivers/egm/sim/VirtualController.h"
#include "drivers/sim/Scene.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

std::atomic<bool> gQuit{false};
void onSignal(int) { gQuit = true; }

const char* kUsage =
    "usage: vgr-egm-sim [options]\n"
    "  --sensor HOST:PORT     where the sensor (vgr-operator's EGM driver) listens "
    "[127.0.0.1:6510]\n"
    "  --bind HOST[:PORT]     the controller's own address [127.0.0.1, any port]\n"
    "  --scenario NAME|FILE   the scene whose robot is simulated [paper-tracking]\n"
    "  --sample-rate MS       EGMActPose \\SampleRate [4]\n"
    "  --duration S           stop after S seconds [run until Ctrl-C]\n"
    "  --faults SPEC          faults on both directions, e.g. loss=0.1,delay=0.005,jitter=0.015\n"
    "                         (loss burst-every burst delay jitter dup reorder truncate flip\n"
    "                          oversize fields)\n"
    "  --faults-to-sensor SPEC  faults on EgmRobot only\n"
    "  --stranger RATE        also send reports 200 mm off from 127.0.0.2 this often\n"
    "  --convergence MM,DEG,S EGM stops when the arm stays within MM and DEG of the target S s\n"
    "  --script T:ACTION,...  at T seconds: motors-off motors-on egm-stop egm-start rapid-stop\n"
    "                         rapid-start pause resume (pause: stop sending, resume: new seqnos)\n";

int fail(const std::string& message) {
    std::fprintf(stderr, "vgr-egm-sim: %s\n%s", message.c_str(), kUsage);
    return 2;
}

bool splitHostPort(const std::string& text, std::string& host, std::uint16_t& port,
                   bool portOptional) {
    const auto colon = text.rfind(':');
    if (colon == std::string::npos) {
        host = text;
        return portOptional && !text.empty();
    }
    host = text.substr(0, colon);
    const long p = std::strtol(text.c_str() + colon + 1, nullptr, 10);
    if (p < 0 || p > 65535 || host.empty()) return false;
    port = static_cast<std::uint16_t>(p);
    return true;
}

struct ScriptStep {
    double atS;
    std::string action;
};

}  // namespace

int main(int argc, char** argv) {
    using namespace vgr;
    egm::VirtualControllerSettings s;
    std::string scenario = "paper-tracking";
    double durationS = 0.0;
    std::vector<ScriptStep> script;
    std::string faultsBoth, faultsToSensor;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) return {};
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            std::printf("%s", kUsage);
            return 0;
        } else if (a == "--sensor") {
            if (!splitHostPort(value(), s.sensorHost, s.sensorPort, false) || s.sensorPort == 0)
                return fail("--sensor: expected HOST:PORT");
        } else if (a == "--bind") {
            if (!splitHostPort(value(), s.bindHost, s.bindPort, true))
                return fail("--bind: expected HOST or HOST:PORT");
        } else if (a == "--scenario") {
            scenario = value();
        } else if (a == "--sample-rate") {
            const double ms = std::atof(value().c_str());
            if (!(ms >= 1.0 && ms <= 1000.0)) return fail("--sample-rate: 1 to 1000 ms");
            s.sampleRateS = ms / 1000.0;
        } else if (a == "--duration") {
            durationS = std::atof(value().c_str());
            if (!(durationS > 0.0)) return fail("--duration: a number of seconds > 0");
        } else if (a == "--faults") {
            faultsBoth = value();
        } else if (a == "--faults-to-sensor") {
            faultsToSensor = value();
        } else if (a == "--stranger") {
            s.strangerRate = std::atof(value().c_str());
            if (!(s.strangerRate >= 0.0 && s.strangerRate <= 1.0))
                return fail("--stranger: a rate from 0 to 1");
        } else if (a == "--convergence") {
            double mm = 0, deg = 0, t = 0;
            if (std::sscanf(value().c_str(), "%lf,%lf,%lf", &mm, &deg, &t) != 3 || mm <= 0 ||
                deg <= 0 || t <= 0)
                return fail("--convergence: expected MM,DEG,SECONDS, all > 0");
            s.convergenceMm = mm;
            s.convergenceRad = deg * 3.14159265358979 / 180.0;
            s.condTimeS = t;
        } else if (a == "--script") {
            std::stringstream items(value());
            std::string item;
            while (std::getline(items, item, ',')) {
                const auto colon = item.find(':');
                if (colon == std::string::npos) return fail("--script: expected T:ACTION");
                script.push_back(
                    {std::atof(item.substr(0, colon).c_str()), item.substr(colon + 1)});
            }
        } else {
            return fail("unknown option '" + a + "'");
        }
    }
    std::string error;
    if (!egm::parseFaultSettings(faultsBoth, s.toController, error)) return fail(error);
    if (!egm::parseFaultSettings(faultsBoth + "," + faultsToSensor, s.toSensor, error))
        return fail(error);
    auto scene = sim::loadScene(scenario);
    if (!scene) return fail("--scenario: " + scene.error());
    s.robot = scene->robot;

    egm::VirtualController controller(s);
    if (Status st = controller.start(); !st) {
        std::fprintf(stderr, "vgr-egm-sim: %s\n", st.message().c_str());
        return 3;
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::printf(
        "vgr-egm-sim: controller of scene '%s' on port %u, sending EgmRobot every %.0f ms "
        "to %s:%u\n",
        scene->name.c_str(), controller.localPort(), s.sampleRateS * 1000.0, s.sensorHost.c_str(),
        s.sensorPort);
    std::fflush(stdout);

    std::size_t nextStep = 0;
    while (!gQuit && (durationS <= 0.0 || controller.now() < durationS)) {
        while (nextStep < script.size() && controller.now() >= script[nextStep].atS) {
            const std::string& act = script[nextStep++].action;
            if (act == "motors-off")
                controller.setMotorsOn(false);
            else if (act == "motors-on")
                controller.setMotorsOn(true);
            else if (act == "egm-stop")
                controller.setEgmRunning(false);
            else if (act == "egm-start")
                controller.setEgmRunning(true);
            else if (act == "rapid-stop")
                controller.setRapidRunning(false);
            else if (act == "rapid-start")
                controller.setRapidRunning(true);
            else if (act == "pause")
                controller.setSending(false);
            else if (act == "resume")
                controller.setSending(true);
            else
                std::fprintf(stderr, "vgr-egm-sim: script action '%s' is unknown\n", act.c_str());
            std::printf("vgr-egm-sim: %.3f s: %s\n", controller.now(), act.c_str());
            std::fflush(stdout);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    controller.stop();
    const auto v = controller.snapshot();
    std::printf(
        "vgr-egm-sim: %.1f s: %llu EgmRobot sent, %llu EgmSensor received, %llu applied, "
        "%llu invalid, %llu outside the limits, %llu moving while not guidable\n",
        v.timeS, static_cast<unsigned long long>(v.sent),
        static_cast<unsigned long long>(v.received), static_cast<unsigned long long>(v.applied),
        static_cast<unsigned long long>(v.invalid),
        static_cast<unsigned long long>(v.outsideLimits),
        static_cast<unsigned long long>(v.whileNotGuidable));
    return 0;
}
