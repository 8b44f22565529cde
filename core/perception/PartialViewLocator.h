#pragma once
// Where the centre of a partly hidden target is. A hidden part moves the visible blob's centroid
// toward what is left, so the centroid is no measurement of the target. But in the paper's cell
// an occluder is nearer the camera than the target (a plate passing above it) and the background
// is either far or has no depth (the untextured table): an edge of the visible blob that borders
// background is a true edge of the target, and one that borders the occluder (its valid nearer
// depth, or the stereo no-depth band along its edge) is not. No depth alone says nothing: the
// untextured table has none, and neither has the part of the target the right camera cannot see
// (the occluder's stereo shadow, the band at the image's left edge). The left image tells them
// apart: the target is printed (it has depth only because it is textured), the table is plain.
// So beyond an edge, textured pixels without depth are the target continuing out of depth's
// sight, and plain ones are background. With the target's known size and
// orientation, each true edge fixes the centre along its axis: centre = edge -+ half the known
// length, or the midpoint when both edges of an axis are true. An axis without a true edge is
// not constrained, and its covariance says so.

#include "core/common/Status.h"
#include "core/perception/BlobAnalyzer.h"
#include "core/perception/PerceptionConfig.h"

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <array>
#include <string>
#include <vector>

namespace vgr {

enum class EdgeKind { True, Occluded, ImageBorder };
const char* toString(EdgeKind kind);

// The left image is textured at (u, v): the grey-level standard deviation of its 5x5
// neighbourhood is above `minStd` (the printed target is; the plain table is not).
bool isTextured(const cv::Mat& left, int u, int v, double minStd);

struct PartialViewInput {
    const cv::Mat* cloud = nullptr;     // CV_32FC3, mm
    const cv::Mat* bandMask = nullptr;  // CV_8UC1, the band-pass mask
    const cv::Mat* labels = nullptr;    // CV_32S, BlobAnalyzer::labels()
    const cv::Mat* left = nullptr;      // CV_8UC1 left image, or null: no texture cue
    Blob blob;
    double bandCentreMm = 0.0;
    double bandHalfWidthMm = 0.0;
    double zMaxMm = 2000.0;
    // Target frame in the camera frame: columns = major axis, minor axis, normal (toward camera).
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    double imageAxisRad = 0.0;                         // the major axis's direction in the image
    Eigen::Vector2d sizeMm = Eigen::Vector2d::Zero();  // full known length along major, minor
    Eigen::Vector3d predictedMm = Eigen::Vector3d::Zero();
};

struct PartialViewEstimate {
    Eigen::Vector3d centreMm = Eigen::Vector3d::Zero();
    // Of centreMm in the camera frame (mm^2): large along an axis without a true edge.
    Eigen::Matrix3d covarianceMm2 = Eigen::Matrix3d::Identity();
    // Edges in the order: major low, major high, minor low, minor high.
    std::array<EdgeKind, 4> edges{EdgeKind::True, EdgeKind::True, EdgeKind::True, EdgeKind::True};
    std::array<double, 4> occludedShare{};
    bool majorConstrained = false;
    bool minorConstrained = false;
    Eigen::Vector2d visibleSpanMm = Eigen::Vector2d::Zero();
    // The axes used: the given ones turned by this about the normal (smallest oriented box).
    double axisCorrectionRad = 0.0;
    bool axisFromEdges = false;  // the correction came from the true edges' directions
    double imageAxisRad = 0.0;   // the major axis used, as an angle in the image
    std::string summary;         // one line: which edges were used and how
};

class PartialViewLocator {
  public:
    // The visible blob's extent along the target's axes (mm), as measured by locate(): the
    // reference size when the target is fully visible.
    Result<Eigen::Vector2d> visibleSpanMm(const PartialViewInput& input,
                                          const PartialViewSettings& settings = {});

    // Fails with the reason when the input is inconsistent or the blob has too few valid points.
    Result<PartialViewEstimate> locate(const PartialViewInput& input,
                                       const PartialViewSettings& settings);

  private:
    struct Extremes {
        Eigen::Vector3d originMm = Eigen::Vector3d::Zero();
        double lo[2] = {0.0, 0.0};
        double hi[2] = {0.0, 0.0};
    };
    Status collect(const PartialViewInput& input, const PartialViewSettings& settings);
    void refineAxes(const PartialViewInput& input, const PartialViewSettings& settings);
    // The angle (mod 90 degrees) of the sides of the target from the blob's true edges.
    Result<double> trueEdgeAngle(const PartialViewInput& input,
                                 const PartialViewSettings& settings);
    // What lies beyond `start` walking along `dir`: background (a true edge), the occluder or
    // the target going on out of depth's sight (occluded), or the image border.
    EdgeKind classifyBeyond(const PartialViewInput& input, const PartialViewSettings& settings,
                            cv::Point2i start, const Eigen::Vector2d& dir) const;
    Eigen::Vector2d imageDirection(const Eigen::Vector3d& axis) const;
    Extremes extremes();
    double occludedShareOf(const PartialViewInput& input, const PartialViewSettings& settings,
                           int axis, bool low, double extremeMm, double& borderShare);

    std::vector<Eigen::Vector3d> points_;  // valid in-band points of the blob
    std::vector<cv::Point2i> pixels_;
    std::vector<double> s_[2];  // along the major and the minor axis, from the origin
    std::vector<double> scratch_;
    Eigen::Vector3d originMm_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis_[2];
    double axisCorrectionRad_ = 0.0;
    bool axisFromEdges_ = false;
    cv::Mat roiMask_, smooth_, gradX_, gradY_;
    std::vector<cv::Point2i> boundary_;
};

}  // namespace vgr
