#pragma once
// The operator of a headless run. Track and step modes: clicks the scene's target once it is
// in the clear (no nearer object over it in the image); tracking starts when the tracker locks
// it (the session's start on click).
// Contour mode: picks the start and end points (the command line's pixels or the scene's
// default points) and starts when the tracker has measured them. A click that does not take is
// tried again on the next frame, five times in all.

#include "app/CommandLine.h"
#include "core/common/Status.h"
#include "core/runtime/OperatorSession.h"
#include "core/runtime/TrackingStage.h"
#include "drivers/sim/SimCell.h"

#include <string>

namespace vgr::app {

class ScriptedOperator {
  public:
    ScriptedOperator(const AppOptions& options, const sim::Scene& scene, std::string targetName);

    // Before perception runs on a frame: clicks what is next through the operator session, as
    // the window's operator does. Fails when the contour's points are not in view.
    Status beforeFrame(const sim::SimCell& cell, const sim::CellTruth* truth,
                       OperatorSession& session);
    // After perception: true on the frame the task can start (a contour is then started through
    // the session; tracking starts on the lock by itself); fails after the fifth try.
    Result<bool> afterFrame(const TrackingResult& result, OperatorSession& session);
    bool started() const { return started_; }

  private:
    bool contour_;
    std::optional<PixelPair> contourPx_;
    const sim::Scene& scene_;
    std::string targetName_;
    bool requested_ = false;
    bool started_ = false;
    int attempts_ = 0;
    std::string lastProblem_;
};

}  // namespace vgr::app
