#pragma once
// The plant one axis sees, as relay tuning identifies it: a velocity command integrated into a
// position, behind a dead time and a first-order lag: G(s) = K e^(-theta s) / (s (T s + 1)).

#include "core/control/PidGains.h"
#include "core/control/StepMetrics.h"

#include <complex>
#include <vector>

namespace vgr {

struct IntegratingPlantModel {
    double gain = 1.0;       // K: measured units per (command unit * s); 1 for our axes
    double deadTimeS = 0.0;  // theta
    double lagS = 0.0;       // T
};

std::complex<double> frequencyResponse(const IntegratingPlantModel& model, double omega);

struct UltimatePoint {
    bool found = false;    // false when the phase never reaches -180 degrees
    double gain = 0.0;     // Ku
    double periodS = 0.0;  // Tu
};
UltimatePoint ultimatePoint(const IntegratingPlantModel& model);

// Simulates `gains` (one AxisController at controlRateHz) on `model` for a step of `amplitude`
// from rest, sampled at the control rate. For the GUI's predicted response; allocates.
std::vector<ResponseSample> predictStep(const PidGains& gains, const IntegratingPlantModel& model,
                                        double amplitude, double durationS,
                                        double controlRateHz = 100.0);

}  // namespace vgr
