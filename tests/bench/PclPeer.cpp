#include "core/perception/CloudPreprocessor.h"

#include "tests/bench/PeerSegmentation.h"
#include <opencv2/core.hpp>
#include <pcl/filters/passthrough.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/euclidean_cluster_comparator.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/organized_connected_component_segmentation.h>

#include <limits>

namespace vgr::bench {

namespace {
constexpr float kClusterToleranceMm = 3.0f;
}

std::vector<PclCloud::Ptr> toPclClouds(const std::vector<const Frame*>& frames, double zMaxMm) {
    std::vector<PclCloud::Ptr> out;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (const Frame* f : frames) {
        const cv::Mat& cloud = f->cloud;
        auto pc = pcl::make_shared<PclCloud>(cloud.cols, cloud.rows);
        for (int r = 0; r < cloud.rows; ++r)
            for (int c = 0; c < cloud.cols; ++c) {
                const cv::Vec3f p = cloud.at<cv::Vec3f>(r, c);
                (*pc)(c, r) = pointIsValid(p, zMaxMm) ? pcl::PointXYZ(p[0], p[1], p[2])
                                                      : pcl::PointXYZ(nan, nan, nan);
            }
        pc->is_dense = false;
        out.push_back(pc);
    }
    return out;
}

PclPeer::PclPeer(const PerceptionConfig& config, Clustering clustering,
                 std::vector<PclCloud::Ptr> clouds)
    : SegmentationPeer(config),
      clustering_(clustering),
      clouds_(std::move(clouds)),
      banded_(pcl::make_shared<PclCloud>()) {}

std::string PclPeer::name() const {
    return clustering_ == Clustering::Organized ? "pcl_organized" : "pcl_euclidean";
}

void PclPeer::clusterOrganized(const PclCloud::Ptr& cloud, double lo, double hi) {
    pcl::PassThrough<pcl::PointXYZ> pass;
    pass.setInputCloud(cloud);
    pass.setFilterFieldName("z");
    pass.setFilterLimits(static_cast<float>(lo), static_cast<float>(hi));
    pass.setKeepOrganized(true);
    pass.filter(*banded_);
    auto comparator =
        pcl::make_shared<pcl::EuclideanClusterComparator<pcl::PointXYZ, pcl::Label>>();
    comparator->setInputCloud(banded_);
    comparator->setDistanceThreshold(kClusterToleranceMm, false);
    pcl::OrganizedConnectedComponentSegmentation<pcl::PointXYZ, pcl::Label> segmentation(
        comparator);
    segmentation.setInputCloud(banded_);
    // A fresh label cloud each time: segment() only resizes it, and stale labels would join
    // unrelated clusters.
    pcl::PointCloud<pcl::Label> labelCloud;
    std::vector<pcl::PointIndices> clusters;
    segmentation.segment(labelCloud, clusters);
    clusters_.clear();
    for (auto& c : clusters)
        if (!c.indices.empty()) clusters_.push_back(std::move(c.indices));
}

void PclPeer::clusterWithKdTree(const PclCloud::Ptr& cloud, double lo, double hi) {
    pcl::PassThrough<pcl::PointXYZ> pass;
    pass.setInputCloud(cloud);
    pass.setFilterFieldName("z");
    pass.setFilterLimits(static_cast<float>(lo), static_cast<float>(hi));
    auto inBand = pcl::make_shared<pcl::Indices>();
    pass.filter(*inBand);
    // extract() builds the tree on the band's points itself.
    auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
    extraction.setClusterTolerance(kClusterToleranceMm);
    extraction.setMinClusterSize(1);
    extraction.setSearchMethod(tree);
    extraction.setInputCloud(cloud);
    extraction.setIndices(inBand);
    std::vector<pcl::PointIndices> clusters;
    extraction.extract(clusters);
    clusters_.clear();
    for (auto& c : clusters) clusters_.push_back(std::move(c.indices));
}

void PclPeer::segment(std::size_t frameIndex, const Frame& frame, double bandCentreMm,
                      std::vector<PeerCandidate>& candidates, const cv::Mat*& labels) {
    const PclCloud::Ptr& cloud = clouds_.at(frameIndex);
    // The same band as the mask's: clipped to (0, zMax].
    const double lo = std::max(bandCentreMm - config_.bandHalfWidthMm, 1e-6);
    const double hi = std::min(bandCentreMm + config_.bandHalfWidthMm, config_.zMaxMm);
    if (clustering_ == Clustering::Organized)
        clusterOrganized(cloud, lo, hi);
    else
        clusterWithKdTree(cloud, lo, hi);

    // Every cluster's pixels, then the same hole filling on them.
    labels_.create(frame.cloud.size(), CV_32S);
    labels_.setTo(0);
    const int width = frame.cloud.cols;
    std::vector<cv::Point2d> sumPx(clusters_.size() + 1, cv::Point2d(0.0, 0.0));
    std::vector<int> measured(clusters_.size() + 1, 0), area(clusters_.size() + 1, 0);
    for (std::size_t k = 0; k < clusters_.size(); ++k) {
        const int label = static_cast<int>(k) + 1;
        int* data = labels_.ptr<int>();
        for (int i : clusters_[k]) {
            data[i] = label;
            sumPx[k + 1] += cv::Point2d(i % width, i / width);
        }
        measured[k + 1] = area[k + 1] = static_cast<int>(clusters_[k].size());
    }
    cv::compare(labels_, 0, mask_, cv::CMP_GT);
    const int holeLabels = findFillableHoles(mask_, config_.holeFillPx, holeLabels_, holes_);
    ownerOfHole_.assign(static_cast<std::size_t>(holeLabels), 0);
    for (const FillableHole& h : holes_) {
        const int owner = labels_.at<int>(h.ownerPx);
        area[static_cast<std::size_t>(owner)] += h.areaPx;
        sumPx[static_cast<std::size_t>(owner)] += h.sumPx;
        ownerOfHole_[static_cast<std::size_t>(h.label)] = owner;
    }
    paintHoles(holeLabels_, ownerOfHole_, labels_);
    candidates.clear();
    for (std::size_t l = 1; l < area.size(); ++l) {
        if (measured[l] < config_.minBlobAreaPx) continue;
        PeerCandidate c;
        c.label = static_cast<int>(l);
        c.areaPx = area[l];
        c.centroidPx = sumPx[l] / area[l];
        candidates.push_back(c);
    }
    positionCandidates(frame, mask_, candidates);
    labels = &labels_;
}

}  // namespace vgr::bench
