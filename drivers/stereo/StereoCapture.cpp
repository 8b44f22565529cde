#include "drivers/stereo/StereoCapture.h"

#include <opencv2/imgproc.hpp>

#include <filesystem>

namespace vgr::stereo {

namespace {

namespace fs = std::filesystem;

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// Files are opened as an image sequence when the name is a printf pattern (left%04d.png),
// else as a video or a single image, by whichever backend takes it.
Status openFile(cv::VideoCapture& capture, const std::string& name) {
    const bool pattern = name.find('%') != std::string::npos;
    if (!pattern && !fs::exists(name)) return Status::failure(name + ": no such file");
    if (pattern) {
        char first[4096];
        bool any = false;
        for (int i = 0; i < 2 && !any; ++i) {
            std::snprintf(first, sizeof first, name.c_str(), i);
            any = fs::exists(first);
        }
        if (!any)
            return Status::failure(name + ": no file of the sequence (tried the numbers 0 and 1)");
    }
    if (!capture.open(name, pattern ? cv::CAP_IMAGES : cv::CAP_ANY))
        return Status::failure(name + ": OpenCV cannot read it as an image sequence or a video");
    return Status::success();
}

Status openDevice(cv::VideoCapture& capture, const std::string& device, int width, int height,
                  double fps) {
    if (!fs::exists(device))
        return Status::failure(device + ": no such device (is it plugged in?)");
    if (!capture.open(device, cv::CAP_V4L2))
        return Status::failure(device +
                               ": cannot be opened (busy with another program, or not "
                               "a V4L2 capture device?)");
    if (width > 0) {
        capture.set(cv::CAP_PROP_FRAME_WIDTH, width);
        capture.set(cv::CAP_PROP_FRAME_HEIGHT, height);
    }
    if (fps > 0.0) capture.set(cv::CAP_PROP_FPS, fps);
    // Two frames at most in the driver's queue: an old frame is a stale frame.
    capture.set(cv::CAP_PROP_BUFFERSIZE, 2);
    const int gotW = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH));
    const int gotH = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT));
    if (width > 0 && (gotW != width || gotH != height))
        return Status::failure(device + ": delivers " + sizeText(gotW, gotH) + ", asked for " +
                               sizeText(width, height) + " (the device does not offer that size)");
    return Status::success();
}

void toGrey(const cv::Mat& in, cv::Mat& out) {
    if (in.channels() == 1)
        out = in;
    else if (in.channels() == 4)
        cv::cvtColor(in, out, cv::COLOR_BGRA2GRAY);
    else
        cv::cvtColor(in, out, cv::COLOR_BGR2GRAY);
}

}  // namespace

Result<std::unique_ptr<StereoCapture>> StereoCapture::open(const StereoCameraSettings& settings) {
    std::unique_ptr<StereoCapture> capture(new StereoCapture(settings));
    if (Status s = capture->openAll(); !s)
        return Result<std::unique_ptr<StereoCapture>>::failure(s.message());
    return capture;
}

Status StereoCapture::openAll() {
    const StereoCameraSettings& s = settings_;
    switch (s.kind) {
        case StereoSourceKind::Files:
            if (Status st = openFile(left_, s.left); !st) return st;
            return openFile(right_, s.right);
        case StereoSourceKind::TwoDevices:
            if (Status st = openDevice(left_, s.left, s.width, s.height, s.fps); !st) return st;
            return openDevice(right_, s.right, s.width, s.height, s.fps);
        case StereoSourceKind::SideBySide:
            return openDevice(left_, s.left, s.width > 0 ? 2 * s.width : 0, s.height, s.fps);
    }
    return Status::failure("unknown source");
}

bool StereoCapture::rewind() {
    if (settings_.kind != StereoSourceKind::Files) return false;
    left_.release();
    right_.release();
    return openAll().ok();
}

bool StereoCapture::checkSize(const cv::Mat& image, const char* which, std::string& problem) const {
    if (settings_.width <= 0 || (image.cols == settings_.width && image.rows == settings_.height))
        return true;
    problem = std::string(which) + " image is " + sizeText(image.cols, image.rows) + ", expected " +
              sizeText(settings_.width, settings_.height);
    return false;
}

StereoCapture::Grab StereoCapture::grab(cv::Mat& left, cv::Mat& right, std::string& problem) {
    const bool files = settings_.kind == StereoSourceKind::Files;
    if (settings_.kind == StereoSourceKind::SideBySide) {
        if (!left_.read(rawLeft_) || rawLeft_.empty()) {
            problem = settings_.left + ": no frame (unplugged?)";
            return Grab::Failed;
        }
        if (rawLeft_.cols % 2 != 0) {
            problem = settings_.left + ": a side-by-side frame of odd width " +
                      std::to_string(rawLeft_.cols);
            return Grab::Failed;
        }
        const int half = rawLeft_.cols / 2;
        cv::Mat grey;
        toGrey(rawLeft_, grey);
        left = grey(cv::Rect(0, 0, half, grey.rows)).clone();
        right = grey(cv::Rect(half, 0, half, grey.rows)).clone();
    } else {
        // Both grabbed first, then decoded: the two exposures as close together as can be.
        const bool gotLeft = left_.grab();
        const bool gotRight = right_.grab();
        if (!gotLeft || !gotRight) {
            if (files && !gotLeft && !gotRight) return Grab::EndOfFiles;
            problem =
                (files ? std::string("the ") + (gotLeft ? "right" : "left") +
                             " sequence ended before the other"
                       : (gotLeft ? settings_.right : settings_.left) + ": no frame (unplugged?)");
            return Grab::Failed;
        }
        if (!left_.retrieve(rawLeft_) || !right_.retrieve(rawRight_) || rawLeft_.empty() ||
            rawRight_.empty()) {
            problem = "a frame could not be decoded";
            return Grab::Failed;
        }
        cv::Mat l, r;
        toGrey(rawLeft_, l);
        toGrey(rawRight_, r);
        left = l.data == rawLeft_.data ? l.clone() : l;
        right = r.data == rawRight_.data ? r.clone() : r;
    }
    if (!checkSize(left, "left", problem) || !checkSize(right, "right", problem))
        return Grab::Failed;
    if (left.size() != right.size()) {
        problem = "the left image is " + sizeText(left.cols, left.rows) + ", the right " +
                  sizeText(right.cols, right.rows);
        return Grab::Failed;
    }
    return Grab::Pair;
}

}  // namespace vgr::stereo
