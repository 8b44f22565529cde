#pragma once
// The recording of a headless run (--record DIR): every frame with its telemetry line, a line
// per control tick, and session.json at the start and the end, in the layout every recording
// has (RecordingSession.h). Messages name --record.

#include "app/CommandLine.h"
#include "app/RecordingSession.h"
#include "core/recording/RecordingWriter.h"
#include "core/runtime/ControlStage.h"
#include "drivers/sim/SimCell.h"

#include <string>

namespace vgr::app {

// What a run on the simulated cell records: the scene, how the run was asked for, the camera as
// its driver reports it, and the rate the scene renders at.
RecordedSession simulatedRunSession(const AppOptions& options, const sim::Scene& scene,
                                    const Intrinsics& camera, const std::string& clock);

class RunRecording {
  public:
    Status open(const std::string& dir, RecordedSession session);
    // A frame, what perception made of it and the truth it was rendered from (if known).
    Status addFrame(const Frame& frame, const TargetObservation& observation,
                    const sim::CellTruth* truth, const std::string& targetName);
    Status addTick(double t, const RobotState& robot, const ControlStage& control,
                   const ControlOutput& out);
    Status close();

  private:
    Status named(Status s) const { return s ? s : Status::failure("--record: " + s.message()); }

    RecordingWriter writer_;
    RecordedSession session_;
};

}  // namespace vgr::app
