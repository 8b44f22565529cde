#pragma once
// Step-response metrics, as the tuning panel and the step-test report show them.

#include <vector>

namespace vgr {

struct ResponseSample {
    double timeS = 0.0;  // since the step
    double setpoint = 0.0;
    double measured = 0.0;
};

struct StepMetrics {
    bool valid = false;             // false when the response never rose through 10 %/90 %
    double riseTimeS = 0.0;         // 10 % to 90 % of the step
    double overshootPct = 0.0;      // peak beyond the final set point, percent of the step
    double settlingTimeS = 0.0;     // last time outside a 2 % band of the step around the set point
    bool settled = false;           // the record ends inside the 2 % band
    double steadyStateError = 0.0;  // mean |error| over the last 10 % of the record, axis units
    double iae = 0.0;               // integral of |error| dt, axis units * s
};

// `samples` start at the step (t = 0); `initial` is the value before the step.
StepMetrics computeStepMetrics(const std::vector<ResponseSample>& samples, double initial,
                               double finalSetpoint);

}  // namespace vgr
