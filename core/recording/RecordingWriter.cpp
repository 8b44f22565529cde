#include "core/recording/RecordingWriter.h"

#include "core/recording/PcdFile.h"

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace vgr {

namespace fs = std::filesystem;

Status RecordingWriter::open(const std::string& dir, const std::string& sessionJson) {
    std::error_code ec;
    if (fs::exists(fs::path(dir) / "session.json", ec))
        return Status::failure(dir +
                               ": already holds a recording (session.json); choose a new "
                               "folder so nothing is overwritten");
    fs::create_directories(fs::path(dir) / "frames", ec);
    if (ec) return Status::failure(dir + ": cannot create the folder: " + ec.message());
    dir_ = dir;
    framesWritten_ = 0;
    if (Status s = writeFileAtomically((fs::path(dir) / "session.json").string(), sessionJson); !s)
        return s;
    telemetry_.open(fs::path(dir) / "telemetry.jsonl", std::ios::app);
    if (!telemetry_) return Status::failure(dir + "/telemetry.jsonl: cannot open for writing");
    return Status::success();
}

Status RecordingWriter::writeFrame(const Frame& frame) {
    if (dir_.empty()) return Status::failure("recording: writeFrame before open");
    char name[32];
    std::snprintf(name, sizeof name, "%06llu", static_cast<unsigned long long>(frame.sequence));
    const fs::path base = fs::path(dir_) / "frames" / name;
    if (Status s = writeOrganizedPcd(base.string() + ".pcd", frame.cloud); !s) return s;
    try {
        if (!cv::imwrite(base.string() + ".png", frame.left))
            return Status::failure(base.string() + ".png: cannot write the left image");
        if (!frame.right.empty() && !cv::imwrite(base.string() + "_right.png", frame.right))
            return Status::failure(base.string() + "_right.png: cannot write the right image");
    } catch (const cv::Exception& e) {
        return Status::failure(base.string() + ".png: " + e.what());
    }
    ++framesWritten_;
    return Status::success();
}

Status RecordingWriter::appendTelemetry(const std::string& jsonLine) {
    if (!telemetry_) return Status::failure(dir_ + "/telemetry.jsonl: not open");
    telemetry_ << jsonLine << '\n';
    telemetry_.flush();
    if (!telemetry_) return Status::failure(dir_ + "/telemetry.jsonl: write failed");
    return Status::success();
}

Status RecordingWriter::close(const std::string& sessionJson) {
    if (dir_.empty()) return Status::success();
    telemetry_.close();
    return writeFileAtomically((fs::path(dir_) / "session.json").string(), sessionJson);
}

}  // namespace vgr
