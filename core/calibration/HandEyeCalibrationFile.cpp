#include "core/calibration/HandEyeCalibrationFile.h"

#include "core/calibration/StereoCalibrationFile.h"

#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

#include <cmath>
#include <filesystem>
#include <functional>

namespace vgr::calib {

Status writeHandEyeCalibration(const HandEyeResult& result, std::size_t sampleCount,
                               const std::string& path) {
    return writeYamlAtomically(path, [&](cv::FileStorage& fs) {
        const HandEyeSolution& chosen = result.chosen();
        cv::Mat m;
        const Eigen::Matrix4d matrix = chosen.cameraInFlange.matrix();
        cv::eigen2cv(matrix, m);
        fs << "camera_in_flange" << m;
        fs << "method" << toString(chosen.method);
        fs << "samples" << static_cast<int>(sampleCount);
        fs << "residual_mm" << chosen.residualMm << "residual_deg" << chosen.residualDeg;
        if (chosen.reprojectionPx) fs << "reprojection_px" << *chosen.reprojectionPx;
        // Every method that solved: residual mm, residual deg, reprojection px (-1: not measured).
        fs << "methods"
           << "[";
        for (const auto& s : result.solutions) {
            fs << "{"
               << "name" << toString(s.method);
            if (s.ok())
                fs << "residual_mm" << s.residualMm << "residual_deg" << s.residualDeg;
            else
                fs << "problem" << s.problem;
            if (s.reprojectionPx) fs << "reprojection_px" << *s.reprojectionPx;
            fs << "}";
        }
        fs << "]";
    });
}

namespace {

// `open` opens the storage (from a file or from text); `path` names the source in messages.
Result<Pose> readMount(const std::function<void(cv::FileStorage&)>& open, const std::string& path) {
    using R = Result<Pose>;
    cv::Mat m;
    try {
        cv::FileStorage fs;
        open(fs);
        if (!fs.isOpened()) return R::failure(path + ": cannot be opened");
        const cv::FileNode node = fs["camera_in_flange"];
        if (node.empty()) return R::failure(path + ": camera_in_flange: missing");
        if (const std::string problem = opencvMatrixProblem(node, 16); !problem.empty())
            return R::failure(path + ": camera_in_flange: " + problem);
        node >> m;
    } catch (const cv::Exception& e) {
        return R::failure(path + ": not an OpenCV YAML/XML file: " + e.err);
    } catch (const std::exception& e) {
        // OpenCV's parser also throws standard exceptions (found by fuzzing the stereo file).
        return R::failure(path + ": not an OpenCV YAML/XML file: " + e.what());
    }
    if (m.rows != 4 || m.cols != 4 || m.channels() != 1)
        return R::failure(path + ": camera_in_flange: expected a 4x4 matrix, got " +
                          std::to_string(m.rows) + "x" + std::to_string(m.cols) + "x" +
                          std::to_string(m.channels()));
    m.convertTo(m, CV_64F);
    Eigen::Matrix4d matrix;
    cv::cv2eigen(m, matrix);
    if (!matrix.allFinite())
        return R::failure(path + ": camera_in_flange: holds a value that is not a finite number");
    const Eigen::Matrix3d r = matrix.topLeftCorner<3, 3>();
    const double orthogonality =
        (r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (orthogonality > 1e-6 || r.determinant() < 0.0)
        return R::failure(path + ": camera_in_flange: the upper 3x3 block is not a rotation");
    if (matrix.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
        return R::failure(path + ": camera_in_flange: the last row must be 0 0 0 1");
    if (matrix.topRightCorner<3, 1>().norm() > 2000.0)
        return R::failure(path +
                          ": camera_in_flange: the camera lies more than 2 m from the "
                          "flange (the file is in mm)");
    Pose p = Pose::Identity();
    p.matrix() = matrix;
    return p;
}

}  // namespace

// The file is read whole and parsed from memory, through the same checks as the fuzzed text.
Result<Pose> readCameraMount(const std::string& path) {
    auto text = readCalibrationText(path);
    if (!text) return Result<Pose>::failure(text.error());
    return parseCameraMount(text.value(), path);
}

Result<Pose> parseCameraMount(const std::string& text, const std::string& sourceName) {
    if (const std::string problem = opencvTextProblem(text); !problem.empty())
        return Result<Pose>::failure(sourceName + ": " + problem);
    return readMount(
        [&text](cv::FileStorage& fs) {
            fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
        },
        sourceName);
}

}  // namespace vgr::calib
