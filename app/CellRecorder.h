#pragma once
// The window's recorder for one open cell: a LiveRecorder on the cell's camera, writing the
// layout --record writes (session.json with the camera playback reads, frames/, telemetry.jsonl
// with one line per frame: the newest observation, the tool pose and, on the simulated cell,
// the truth). One recording at a time; a new start after a stop is a new take.

#include "app/CellSession.h"
#include "core/recording/LiveRecorder.h"
#include "core/recording/SessionRecorder.h"

#include <memory>

namespace vgr::app {

class CellRecorder final : public SessionRecorder {
  public:
    explicit CellRecorder(CellSession& cell);
    ~CellRecorder() override;

    Status startRecording(const std::string& dir) override;
    void stopRecording() override;
    RecordingProgress recordingProgress() const override;

    // Space a recording leaves free on its disk (it stops before); tests make the disk "full".
    void setKeepFreeBytes(std::uint64_t bytes) { keepFreeBytes_ = bytes; }

  private:
    CellSession& cell_;
    std::unique_ptr<LiveRecorder> recorder_;
    std::uint64_t takes_ = 0;
    std::uint64_t keepFreeBytes_ = 256ull << 20;
};

}  // namespace vgr::app
