// vgr-bench: the per-frame perception step against what a PCL user would write for the same
// segmentation, and against the memory floor, on 640x480 clouds of the simulated paper scene.
// Prints a table; with --json FILE writes the medians (ms). Asserts nothing about time.

#include "core/perception/BlobAnalyzer.h"
#include "core/perception/CloudPreprocessor.h"
#include "core/perception/PartialViewLocator.h"
#include "core/perception/RunLengthLabeller.h"
#include "core/perception/SurfaceMeasurer.h"
#include "core/perception/TargetTracker.h"
#include "drivers/sim/Scene.h"
#include "drivers/sim/SimCell.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <pcl/console/print.h>
#include <pcl/filters/passthrough.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/euclidean_cluster_comparator.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/organized_connected_component_segmentation.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

using namespace vgr;

namespace {

using Clock = std::chrono::steady_clock;

double medianMs(int repetitions, const std::function<void(int)>& run) {
    std::vector<double> ms;
    for (int i = 0; i < repetitions; ++i) {
        const auto t0 = Clock::now();
        run(i);
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    std::nth_element(ms.begin(), ms.begin() + static_cast<std::ptrdiff_t>(ms.size() / 2), ms.end());
    return ms[ms.size() / 2];
}

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const cv::Mat& cloud) {
    auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>(cloud.cols, cloud.rows);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int r = 0; r < cloud.rows; ++r)
        for (int c = 0; c < cloud.cols; ++c) {
            const cv::Vec3f p = cloud.at<cv::Vec3f>(r, c);
            const bool valid = pointIsValid(p, 2000.0);
            (*out)(c, r) = valid ? pcl::PointXYZ(p[0], p[1], p[2]) : pcl::PointXYZ(nan, nan, nan);
        }
    out->is_dense = false;
    return out;
}

Eigen::Vector3d meanOf(const pcl::PointCloud<pcl::PointXYZ>& cloud, const pcl::Indices& indices) {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int i : indices) m += cloud[i].getVector3fMap().cast<double>();
    return m / std::max<std::size_t>(indices.size(), 1);
}

// The cluster whose mean is nearest `to` among clusters of at least `minSize` points.
Eigen::Vector3d nearestClusterMean(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                   const std::vector<pcl::PointIndices>& clusters,
                                   std::size_t minSize, const Eigen::Vector3d& to) {
    Eigen::Vector3d best = Eigen::Vector3d::Constant(1e9);
    for (const auto& c : clusters) {
        if (c.indices.size() < minSize) continue;
        const Eigen::Vector3d m = meanOf(cloud, c.indices);
        if ((m - to).norm() < (best - to).norm()) best = m;
    }
    return best;
}

// Mean of the points of our chosen blob: the 4-connected component of the band-pass mask under
// the reported centroid (the tracker fills holes, which adds no points).
Eigen::Vector3d ourBlobMean(const cv::Mat& cloud, const TargetObservation& o) {
    cv::Mat labels;
    cv::connectedComponents(o.explanation.bandPassMask, labels, 4, CV_32S);
    int label = 0;
    for (const auto& c : o.explanation.candidates)
        if (c.chosen) {
            const cv::Point2i p(cvRound(c.centroidPx.x), cvRound(c.centroidPx.y));
            label = labels.at<int>(p);
            for (int r = 0; label == 0 && r < 10; ++r)  // centroid on a hole: look around
                for (int dy = -r; dy <= r && label == 0; ++dy)
                    for (int dx = -r; dx <= r && label == 0; ++dx) {
                        const cv::Point2i q = p + cv::Point2i(dx, dy);
                        if (q.inside(cv::Rect(0, 0, labels.cols, labels.rows)))
                            label = labels.at<int>(q);
                    }
        }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (int r = 0; r < cloud.rows; ++r)
        for (int c = 0; c < cloud.cols; ++c)
            if (label != 0 && labels.at<int>(r, c) == label) {
                const cv::Vec3f p = cloud.at<cv::Vec3f>(r, c);
                sum += Eigen::Vector3d(p[0], p[1], p[2]);
                ++n;
            }
    return n > 0 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d::Constant(1e9);
}

}  // namespace

int main(int argc, char** argv) {
    std::string jsonPath;
    int repetitions = 200;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--json" && i + 1 < argc)
            jsonPath = argv[++i];
        else if (a == "--repetitions" && i + 1 < argc)
            repetitions = std::max(5, std::atoi(argv[++i]));
        else {
            std::fprintf(stderr, "usage: vgr-bench [--json FILE] [--repetitions N]\n");
            return a == "--help" ? 0 : 2;
        }
    }

    pcl::console::setVerbosityLevel(pcl::console::L_ERROR);  // PassThrough warns on every call

    // Frames of the simulated paper scene, the target selected by a click on its true centre.
    auto scene = sim::loadBuiltinScene("paper-tracking");
    if (!scene) {
        std::fprintf(stderr, "vgr-bench: %s\n", scene.error().c_str());
        return 1;
    }
    sim::SimCell cell(scene.value(), 1);
    if (Status s = cell.camera()->start(); !s) {
        std::fprintf(stderr, "vgr-bench: %s\n", s.message().c_str());
        return 1;
    }
    // From t = 1 s: the target is clear of its neighbours in the image (before that it nearly
    // touches a static plate, and the tracker re-runs the band-pass narrower to split them).
    std::vector<std::shared_ptr<const Frame>> frames;
    cell.advanceTo(1.0);
    for (double t = 1.0; frames.size() < 16; t += 1.0 / 30.0)
        for (auto& f : cell.advanceTo(t)) frames.push_back(f);
    const Intrinsics k = cell.camera()->intrinsics();
    const auto truth = cell.truthOfFrame(frames.front()->sequence);
    const Eigen::Vector3d target =
        truth->cameraInBase.inverse() * truth->find("target")->poseInBase.translation();
    const cv::Point2i click(cvRound(k.fx * target.x() / target.z() + k.cx),
                            cvRound(k.fy * target.y() / target.z() + k.cy));

    PerceptionConfig config;
    TargetTracker tracker(config);
    TargetObservation selected = tracker.select(*frames.front(), click);
    if (selected.status != TargetStatus::Locked) {
        std::fprintf(stderr, "vgr-bench: selection failed: %s\n", selected.reason.c_str());
        return 1;
    }
    const double band = selected.heightMm;
    const double half = config.bandHalfWidthMm;

    // 1. The full per-frame step, one thread: pre-process (validity), band-pass, blobs, hole
    //    filling, association, window and plane-fit measurement, observation with its mask.
    cv::setNumThreads(1);
    TargetObservation last;
    double t = frames.back()->timestampS;
    const double perceptionMs = medianMs(repetitions, [&](int i) {
        Frame f = *frames[static_cast<std::size_t>(i) % frames.size()];
        t += 1.0 / 30.0;
        f.timestampS = t;  // a static replay: the filter sees the same scene advance in time
        last = tracker.update(f);
    });
    const Frame& frame = *frames.front();

    // 2. The memory floor: one pass reading the z of every point.
    volatile float sink = 0.0f;
    const double floorMs = medianMs(repetitions, [&](int) {
        float s = 0.0f;
        for (int r = 0; r < frame.cloud.rows; ++r) {
            const float* p = frame.cloud.ptr<float>(r);
            for (int c = 0; c < frame.cloud.cols; ++c) s += p[3 * c + 2];
        }
        sink = s;
    });

    // Stage rows, to show where the step's time goes and why the band-pass is hand-written.
    cv::Mat mask, zOnly, cvMask, labels, stats, centroids;
    const double fusedBandMs =
        medianMs(repetitions, [&](int) { bandPassMask(frame.cloud, 2000.0, band, half, mask); });
    const double opencvBandMs = medianMs(repetitions, [&](int) {
        cv::extractChannel(frame.cloud, zOnly, 2);
        cv::inRange(zOnly, std::max(band - half, 1e-6), band + half, cvMask);
    });
    const double opencvLabellingMs = medianMs(repetitions, [&](int) {
        cv::connectedComponentsWithStats(mask, labels, stats, centroids, 4, CV_32S);
    });
    RunLengthLabeller labeller;
    std::vector<ComponentStats> runStats;
    const double labellingMs =
        medianMs(repetitions, [&](int) { labeller.label(mask, labels, runStats); });
    // The rest of the step on the target's blob: blob analysis as the tracker runs it, the
    // measurement (window and plane fit), and the visible span the tracker records every frame
    // the target is in full view (PartialViewLocator).
    BlobAnalyzer blobAnalyzer;
    std::vector<Blob> blobs;
    const BlobSettings blobSettings{config.minBlobAreaPx, config.holeFillPx};
    const double blobsMs =
        medianMs(repetitions, [&](int) { blobAnalyzer.analyze(mask, blobSettings, blobs); });
    const Blob* targetBlob = nullptr;
    for (const Blob& b : blobs)
        if (targetBlob == nullptr || cv::norm(b.centroidPx - last.centroidPx) <
                                         cv::norm(targetBlob->centroidPx - last.centroidPx))
            targetBlob = &b;
    SurfaceMeasurer measurer;
    PartialViewLocator partialView;
    PartialViewInput spanInput;
    spanInput.cloud = &frame.cloud;
    spanInput.bandMask = &mask;
    spanInput.labels = &blobAnalyzer.labels();
    spanInput.bandCentreMm = band;
    spanInput.bandHalfWidthMm = half;
    spanInput.zMaxMm = config.zMaxMm;
    spanInput.axes = last.pose.linear();
    double measureMs = 0.0, spanMs = 0.0;
    if (targetBlob != nullptr) {
        spanInput.blob = *targetBlob;
        measureMs = medianMs(repetitions, [&](int) {
            (void)measurer.onBlob(frame.cloud, mask, blobAnalyzer.labels(), *targetBlob, config);
        });
        spanMs = medianMs(repetitions, [&](int) { (void)partialView.visibleSpanMm(spanInput); });
    }

    // 3. PCL, organized: PassThrough on z keeping the cloud organized, then organized connected
    //    components with a Euclidean comparator. Labelling only.
    const auto pclCloud = toPcl(frame.cloud);
    auto banded = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    std::vector<pcl::PointIndices> organizedClusters;
    const int pclRepetitions = std::max(5, repetitions / 4);
    const double pclOrganizedMs = medianMs(pclRepetitions, [&](int) {
        pcl::PassThrough<pcl::PointXYZ> pass;
        pass.setInputCloud(pclCloud);
        pass.setFilterFieldName("z");
        pass.setFilterLimits(static_cast<float>(band - half), static_cast<float>(band + half));
        pass.setKeepOrganized(true);
        pass.filter(*banded);
        auto comparator =
            pcl::make_shared<pcl::EuclideanClusterComparator<pcl::PointXYZ, pcl::Label>>();
        comparator->setInputCloud(banded);
        comparator->setDistanceThreshold(3.0f, false);
        pcl::OrganizedConnectedComponentSegmentation<pcl::PointXYZ, pcl::Label> segmentation(
            comparator);
        segmentation.setInputCloud(banded);
        // A fresh label cloud each time: segment() only resizes it, and stale labels from a
        // previous call would join unrelated clusters.
        pcl::PointCloud<pcl::Label> labelCloud;
        organizedClusters.clear();
        segmentation.segment(labelCloud, organizedClusters);
    });

    // 4. PCL, unorganized: EuclideanClusterExtraction on the band-passed points.
    auto bandPoints = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (const auto& p : *banded)
        if (std::isfinite(p.z)) bandPoints->push_back(p);
    std::vector<pcl::PointIndices> euclideanClusters;
    const double pclEuclideanMs = medianMs(3, [&](int) {
        auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
        tree->setInputCloud(bandPoints);
        pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
        extraction.setClusterTolerance(3.0);
        extraction.setMinClusterSize(config.minBlobAreaPx);
        extraction.setSearchMethod(tree);
        extraction.setInputCloud(bandPoints);
        euclideanClusters.clear();
        extraction.extract(euclideanClusters);
    });

    // Do the three find the same target blob? Compare the 3-D means of their target clusters.
    const TargetObservation check = tracker.select(frame, click);
    const Eigen::Vector3d ours = ourBlobMean(frame.cloud, check);
    const Eigen::Vector3d organized = nearestClusterMean(
        *banded, organizedClusters, static_cast<std::size_t>(config.minBlobAreaPx), ours);
    const Eigen::Vector3d euclidean = nearestClusterMean(
        *bandPoints, euclideanClusters, static_cast<std::size_t>(config.minBlobAreaPx), ours);
    const double organizedDiff = (organized - ours).norm(),
                 euclideanDiff = (euclidean - ours).norm();
    if (std::getenv("VGR_BENCH_VERBOSE") != nullptr) {
        for (std::size_t i = 0; i < organizedClusters.size(); ++i)
            if (organizedClusters[i].indices.size() >= 150) {
                const Eigen::Vector3d m = meanOf(*banded, organizedClusters[i].indices);
                std::printf("organized cluster %zu: %zu points at %.1f %.1f %.1f\n", i,
                            organizedClusters[i].indices.size(), m.x(), m.y(), m.z());
            }
        for (std::size_t i = 0; i < euclideanClusters.size(); ++i) {
            const Eigen::Vector3d m = meanOf(*bandPoints, euclideanClusters[i].indices);
            std::printf("euclidean cluster %zu: %zu points at %.1f %.1f %.1f\n", i,
                        euclideanClusters[i].indices.size(), m.x(), m.y(), m.z());
        }
    }
    const bool sameTarget = organizedDiff <= 2.0 && euclideanDiff <= 2.0;

    std::printf(
        "vgr-bench: simulated paper scene, %dx%d cloud, %zu frames replayed, band %.0f +- %.0f mm, "
        "%d repetitions (PCL organized %d, Euclidean 3), one thread\n\n",
        frame.cloud.cols, frame.cloud.rows, frames.size(), band, half, repetitions, pclRepetitions);
    std::printf("  %-22s %10s  %s\n", "method", "median ms", "what");
    std::printf(
        "  %-22s %10.3f  %s\n", "perception_ms", perceptionMs,
        "full step: validity, band-pass, blobs, holes, association, plane fit, observation");
    std::printf(
        "  %-22s %10.3f  %s\n", "pcl_organized_ms", pclOrganizedMs,
        "PassThrough (organized) + OrganizedConnectedComponentSegmentation (3 mm), labels only");
    std::printf("  %-22s %10.3f  %s\n", "pcl_euclidean_ms", pclEuclideanMs,
                "EuclideanClusterExtraction, 3 mm");
    std::printf("  %-22s %10.3f  %s\n", "floor_ms", floorMs, "one pass reading z of every point");
    std::printf("  %-22s %10.3f  %s\n", "  stage: band-pass", fusedBandMs,
                "fused validity + band, as in the step");
    std::printf("  %-22s %10.3f  %s\n", "  stage: band (OpenCV)", opencvBandMs,
                "extractChannel + inRange, same mask");
    std::printf("  %-22s %10.3f  %s\n", "  stage: labelling", labellingMs,
                "run-length 4-connected, as in the step");
    std::printf("  %-22s %10.3f  %s\n", "  stage: labels (OpenCV)", opencvLabellingMs,
                "connectedComponentsWithStats 4-conn, same labels");
    std::printf("  %-22s %10.3f  %s\n", "  stage: blobs", blobsMs,
                "BlobAnalyzer: runs, hole filling, labels, moments, as in the step");
    std::printf("  %-22s %10.3f  %s\n", "  stage: measurement", measureMs,
                "SurfaceMeasurer::onBlob on the target: window and plane fit");
    std::printf("  %-22s %10.3f  %s\n", "  stage: visible span", spanMs,
                "PartialViewLocator::visibleSpanMm on the target, every 10th full-view frame");
    std::printf(
        "\n  ratios: perception/floor %.2f (target <= 3), pcl_organized/perception %.2f (target >= "
        "1.5), "
        "pcl_euclidean/perception %.0f (target >= 100)\n",
        perceptionMs / floorMs, pclOrganizedMs / perceptionMs, pclEuclideanMs / perceptionMs);
    std::printf(
        "  same target blob: %s (PCL organized %.2f mm, Euclidean %.2f mm from ours; ours at %.1f "
        "%.1f %.1f mm)\n",
        sameTarget ? "yes" : "NO", organizedDiff, euclideanDiff, ours.x(), ours.y(), ours.z());
    std::printf("  last observation: %s, %s\n", toString(last.status), last.reason.c_str());
    (void)sink;

    if (!jsonPath.empty()) {
        nlohmann::json j;
        j["perception_ms"] = perceptionMs;
        j["pcl_organized_ms"] = pclOrganizedMs;
        j["pcl_euclidean_ms"] = pclEuclideanMs;
        j["floor_ms"] = floorMs;
        j["stage_band_pass_ms"] = fusedBandMs;
        j["stage_band_pass_opencv_ms"] = opencvBandMs;
        j["stage_labelling_ms"] = labellingMs;
        j["stage_labelling_opencv_ms"] = opencvLabellingMs;
        j["stage_blobs_ms"] = blobsMs;
        j["stage_measurement_ms"] = measureMs;
        j["stage_visible_span_ms"] = spanMs;
        j["same_target_blob"] = sameTarget;
        j["pcl_organized_target_offset_mm"] = organizedDiff;
        j["pcl_euclidean_target_offset_mm"] = euclideanDiff;
        j["cloud"] = {frame.cloud.cols, frame.cloud.rows};
        j["repetitions"] = repetitions;
        std::ofstream out(jsonPath);
        if (!out) {
            std::fprintf(stderr, "vgr-bench: cannot write %s\n", jsonPath.c_str());
            return 1;
        }
        out << j.dump(2) << "\n";
    }
    return sameTarget ? 0 : 3;
}
