#pragma once
// Relay auto-tuning (Astrom-Hagglund) of one axis. The axis is driven with +-d around its
// operating point, switching when the error leaves a hysteresis band +-h, until it settles into
// a limit cycle. The describing function's Ku = 4 d / (pi a) assumes a sinusoidal measurement;
// on an integrator the cycle is a triangle and that estimate is ~20 % low. So the point of the
// frequency response at the cycle's frequency is measured directly instead: the ratio of the
// first Fourier harmonics of measurement and output over the measured cycles, G(jw) = Y1 / U1
// (exact for a linear plant in a periodic steady state, whatever the waveform and hysteresis).
//
// Identification: an integrating plant G = K e^(-theta s) / (s (T s + 1)) with K known (1 for our
// axes: a velocity command integrates exactly into the pose target) is fitted to that point: its
// magnitude gives T, its phase gives theta. Ku and Tu are those of the fitted model.
//
// Tuning rule: SIMC for an integrating process (Skogestad 2003), PI form, the lag folded into the
// dead time (theta' = theta + T, which the relay cannot tell apart well at one frequency), with
// tau_c = lambda theta':
//   kp = 1 / (K (tau_c + theta')),  ki = kp / Ti,  Ti = 4 (tau_c + theta'),  kd = 0.
// lambda = 2 (SIMC's "tight" choice is 1) leaves margin for the camera's latency jitter and the
// acceleration limit, which a 70 mm step reaches and a small relay cycle does not. SIMC's PI zero
// makes a set-point step overshoot; a set-point weight b < 1 moves that zero. b = 0.5 would cancel
// it against a closed-loop pole of the delay-free design; with the real delay that is too slow,
// and b = 0.7 was measured on the TestPlant (tests/control) as the best compromise (70 mm step on
// x: overshoot ~1.2 %, rise ~0.5 s, settling ~0.9 s; b = 0.85 gives ~10 % overshoot).
// Ziegler-Nichols and Tyreus-Luyben, made for self-regulating plants, overshoot far more here.

#include "core/control/PidGains.h"
#include "core/control/PlantModel.h"

#include <complex>
#include <string>

namespace vgr {

struct RelayAutotuneConfig {
    double relayAmplitude = 20.0;  // d, axis output units (mm/s or rad/s)
    double hysteresis = 0.3;       // h, axis units (mm or rad); above the measurement noise
    int cyclesToSkip = 2;          // transient cycles ignored
    int cyclesToMeasure = 6;       // cycles averaged
    double timeoutS = 20.0;
    double maxExcursion = 50.0;          // |error| beyond this aborts (mm or rad)
    double plantGain = 1.0;              // K
    double lambda = 2.0;                 // tau_c / theta'; larger is slower and more robust
    double setpointWeight = 0.7;         // b, see above
    double minDerivativeFilterS = 0.03;  // the camera's staircase must not reach the derivative
    double outputLimit = 0.0;            // copied into the proposed gains
    double rateLimit = 0.0;
};

struct RelayAutotuneResult {
    bool ok = false;
    std::string message;                 // why it failed
    double relayAmplitudeOfCycle = 0.0;  // a
    double relayPeriodS = 0.0;           // period of the limit cycle
    std::complex<double> response;       // G(jw) at w = 2 pi / relayPeriodS
    double ultimateGain = 0.0;           // Ku of the identified model
    double ultimatePeriodS = 0.0;        // Tu of the identified model
    IntegratingPlantModel model;
    PidGains proposed;
};

// SIMC gains for a model, as described above.
PidGains proposeGains(const IntegratingPlantModel& model, const RelayAutotuneConfig& config);
// Fits the model to one point G(jw) of the frequency response, for a plant gain K.
IntegratingPlantModel identifyFromFrequencyPoint(std::complex<double> response, double omega,
                                                 double plantGain);

class RelayAutotuner {
  public:
    explicit RelayAutotuner(const RelayAutotuneConfig& config = {}) : config_(config) {}

    void start(double setpoint);
    // One tick: returns the output to apply to the axis (loop sign convention).
    double update(double measurement, double dt);

    bool running() const { return running_; }
    bool done() const { return done_; }
    double progress() const;
    const RelayAutotuneResult& result() const { return result_; }

  private:
    void fail(std::string message);
    void finish();

    RelayAutotuneConfig config_;
    double setpoint_ = 0.0;
    double output_ = 0.0;
    double elapsedS_ = 0.0;
    double lastRiseS_ = -1.0;  // time of the last switch to +d
    double cycleMax_ = 0.0, cycleMin_ = 0.0;
    int cycles_ = 0;  // complete cycles seen
    double sumPeriod_ = 0.0, sumAmplitude_ = 0.0;
    double previousPeriodS_ = 0.0;
    std::complex<double> harmonicY_, harmonicU_, sumResponse_;
    int measured_ = 0;
    bool running_ = false;
    bool done_ = false;
    RelayAutotuneResult result_;
};

}  // namespace vgr
