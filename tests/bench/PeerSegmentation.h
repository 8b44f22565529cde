#pragma once
// What a user of OpenCV or PCL would write for our segmentation, doing the same work on the
// same frames: the band-pass on z around the target's height, 4-connected components, the same
// hole filling (enclosed background up to holeFillPx joins its blob), the same minimum size, the
// pixel centroid of the filled blob and the same window average there for its 3-D position.
// Each peer then picks its own target by the same rule as ours: at the click, the blob under it
// or else the nearest; afterwards the blob nearest a constant-velocity prediction, inside the
// size and position gates. Nothing here looks at what our tracker chose.

#include "core/camera/Frame.h"
#include "core/perception/BlobAnalyzer.h"
#include "core/perception/PerceptionConfig.h"

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vgr::bench {

struct PeerCandidate {
    int label = 0;
    double areaPx = 0.0;  // after hole filling
    cv::Point2d centroidPx;
    bool hasPosition = false;
    Eigen::Vector3d positionMm = Eigen::Vector3d::Zero();
};

// Background regions of `mask` (4-connected, not reaching the border, at most maxHolePx): the
// holes our blob analysis fills. `ownerPx` is a foreground pixel 4-adjacent to the hole.
struct FillableHole {
    int label = 0;  // in holeLabels
    cv::Rect bbox;
    int areaPx = 0;
    cv::Point2d sumPx;  // sum of the hole's pixel coordinates
    cv::Point ownerPx;
};
// Returns the number of labels in holeLabels (0 is the foreground).
int findFillableHoles(const cv::Mat& mask, int maxHolePx, cv::Mat& holeLabels,
                      std::vector<FillableHole>& holes);
// Writes `value[hole label]` into `out` (CV_8U or CV_32S) wherever it is not 0: one pass over the
// image for all holes (a noisy plate has thousands of one-pixel holes).
void paintHoles(const cv::Mat& holeLabels, const std::vector<int>& value, cv::Mat& out);

// The shared selection and association rule of the peers.
class PeerAssociation {
  public:
    explicit PeerAssociation(const PerceptionConfig& config) : config_(config) {}
    // The candidate with `labelAtClick`, else the one whose centroid is nearest the click.
    int select(const std::vector<PeerCandidate>& candidates, int labelAtClick, cv::Point2i click,
               double timeS);
    // The candidate nearest the predicted position inside the gates, or -1 (then it coasts).
    int update(const std::vector<PeerCandidate>& candidates, double timeS);
    double predictedHeightMm(double timeS) const;

  private:
    PerceptionConfig config_;
    Eigen::Vector3d positionMm_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocityMmS_ = Eigen::Vector3d::Zero();
    double timeS_ = 0.0;
    double referenceAreaPx_ = 0.0;
    double referenceDepthMm_ = 0.0;
};

// One peer: select on a frame by a click, then follow frame by frame. Returns the 3-D position
// (camera frame) of its target, or nothing when it has none in this frame.
class SegmentationPeer {
  public:
    explicit SegmentationPeer(const PerceptionConfig& config) : config_(config), track_(config) {}
    virtual ~SegmentationPeer() = default;
    virtual std::string name() const = 0;

    std::optional<Eigen::Vector3d> select(std::size_t frameIndex, const Frame& frame,
                                          cv::Point2i click);
    std::optional<Eigen::Vector3d> update(std::size_t frameIndex, const Frame& frame);

  protected:
    // Candidates of one frame with the band centred on `bandCentreMm`; `labels` (CV_32S) maps
    // pixels to candidate labels.
    virtual void segment(std::size_t frameIndex, const Frame& frame, double bandCentreMm,
                         std::vector<PeerCandidate>& candidates, const cv::Mat*& labels) = 0;
    // Window average at each candidate's centroid, over the points in `bandMask`.
    void positionCandidates(const Frame& frame, const cv::Mat& bandMask,
                            std::vector<PeerCandidate>& candidates) const;

    PerceptionConfig config_;

  private:
    PeerAssociation track_;
    std::vector<PeerCandidate> candidates_;
};

// Ours cut to the same work as the peers: the band mask, BlobAnalyzer (run-length labels, hole
// filling, moments), the window average and the peers' association; no plane fit, no filter.
class BlobAnalyzerPeer : public SegmentationPeer {
  public:
    using SegmentationPeer::SegmentationPeer;
    std::string name() const override { return "ours_segmentation"; }

  protected:
    void segment(std::size_t frameIndex, const Frame& frame, double bandCentreMm,
                 std::vector<PeerCandidate>& candidates, const cv::Mat*& labels) override;

  private:
    BlobAnalyzer analyzer_;
    cv::Mat band_;
    std::vector<Blob> blobs_;
};

// OpenCV: our band mask, holes filled from connectedComponentsWithStats of its complement, then
// connectedComponentsWithStats (4-connected) for areas and centroids.
class OpenCvPeer : public SegmentationPeer {
  public:
    using SegmentationPeer::SegmentationPeer;
    std::string name() const override { return "opencv_components"; }

  protected:
    void segment(std::size_t frameIndex, const Frame& frame, double bandCentreMm,
                 std::vector<PeerCandidate>& candidates, const cv::Mat*& labels) override;

  private:
    cv::Mat band_, filled_, holeLabels_, labels_, stats_, centroids_;
    std::vector<FillableHole> holes_;
    std::vector<int> filledOfLabel_, fillValue_;
};

using PclCloud = pcl::PointCloud<pcl::PointXYZ>;
// The frames as PCL clouds (invalid points NaN), made once, outside any timing: a PCL user's
// driver would deliver them so.
std::vector<PclCloud::Ptr> toPclClouds(const std::vector<const Frame*>& frames, double zMaxMm);

// PCL: clusters (3 mm) from pcl::PassThrough on z, then either organized connected components
// (EuclideanClusterComparator) or a k-d tree and EuclideanClusterExtraction. Holes are filled
// the same way on the clusters' pixels (PCL has no 2-D hole filling); areas, centroids and
// positions as for the others.
class PclPeer : public SegmentationPeer {
  public:
    enum class Clustering { Organized, EuclideanKdTree };
    PclPeer(const PerceptionConfig& config, Clustering clustering,
            std::vector<PclCloud::Ptr> clouds);
    std::string name() const override;

  protected:
    void segment(std::size_t frameIndex, const Frame& frame, double bandCentreMm,
                 std::vector<PeerCandidate>& candidates, const cv::Mat*& labels) override;

  private:
    void clusterOrganized(const PclCloud::Ptr& cloud, double lo, double hi);
    void clusterWithKdTree(const PclCloud::Ptr& cloud, double lo, double hi);

    Clustering clustering_;
    std::vector<PclCloud::Ptr> clouds_;
    PclCloud::Ptr banded_;
    std::vector<std::vector<int>> clusters_;  // organized-cloud indices
    cv::Mat labels_, mask_, holeLabels_;
    std::vector<FillableHole> holes_;
    std::vector<int> ownerOfHole_;
};

}  // namespace vgr::bench
