#include "ui/ObservationView.h"

#include <QCoreApplication>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace vgr::ui {
namespace {

std::optional<QPointF> projectToImage(const Eigen::Vector3d& p, const Intrinsics& k) {
    if (!(p.z() > 1e-6) || !p.allFinite()) return std::nullopt;
    return QPointF(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
}

const CandidateExplanation* chosenCandidate(const TargetObservation& o) {
    for (const auto& c : o.explanation.candidates)
        if (c.chosen) return &c;
    return nullptr;
}

QString scoreReason(const CandidateExplanation& c) { return QString::fromStdString(c.reason); }

}  // namespace

void addObservationToOverlay(const TargetObservation& o, const Intrinsics& k,
                             ImageOverlay& overlay) {
    overlay.bandPassMask = maskToImage(o.explanation.bandPassMask);
    overlay.chosenReason = QString::fromStdString(o.explanation.decision);
    overlay.blobs.clear();
    for (const CandidateExplanation& c : o.explanation.candidates) {
        OverlayBlob b;
        b.id = c.id;
        b.bbox = QRectF(c.bbox.x, c.bbox.y, c.bbox.width, c.bbox.height);
        b.centroid = QPointF(c.centroidPx.x, c.centroidPx.y);
        b.areaPx = c.areaPx;
        // The likelihood share is the score the operator can compare across candidates.
        b.score = c.likelihoodShare;
        b.reason = scoreReason(c);
        b.chosen = c.chosen;
        overlay.blobs.push_back(b);
    }
    overlay.targetBox.reset();
    overlay.targetCentroid.reset();
    overlay.predicted.reset();
    overlay.majorAxis = QLineF();
    overlay.minorAxis = QLineF();
    if (o.measured()) {
        if (const CandidateExplanation* c = chosenCandidate(o))
            overlay.targetBox = QRectF(c->bbox.x, c->bbox.y, c->bbox.width, c->bbox.height);
        overlay.targetCentroid = QPointF(o.centroidPx.x, o.centroidPx.y);
        // Axes drawn half the blob's size long, from the measured pose projected into the image.
        const Eigen::Vector3d origin = o.pose.translation();
        double halfLengthMm = 40.0;
        if (overlay.targetBox && origin.z() > 0.0)
            halfLengthMm = 0.5 * std::max(overlay.targetBox->width(), overlay.targetBox->height()) *
                           origin.z() / k.fx;
        const Eigen::Matrix3d r = o.pose.linear();
        const auto c0 = projectToImage(origin, k);
        const auto major = projectToImage(origin + r.col(0) * halfLengthMm, k);
        const auto minor = projectToImage(origin + r.col(1) * halfLengthMm * 0.6, k);
        if (c0 && major) overlay.majorAxis = QLineF(*c0, *major);
        if (c0 && minor) overlay.minorAxis = QLineF(*c0, *minor);
    } else if (o.status == TargetStatus::Occluded) {
        // Not seen: the pose is the filter's prediction, which is what the operator should see.
        overlay.predicted = projectToImage(o.pose.translation(), k);
    }
}

QString predictedAxesNote(const TargetObservation& o) {
    if (o.status == TargetStatus::Occluded)
        return QCoreApplication::translate("ObservationView", "position predicted: target hidden");
    if (!o.measured()) return {};
    static const char* const kNames[] = {"x", "y", "z", "roll", "pitch", "yaw"};
    QStringList predicted;
    for (int i = 0; i < 6; ++i)
        if (!o.quality.trusted[i]) predicted << QString::fromLatin1(kNames[i]);
    if (predicted.isEmpty()) return {};
    return QCoreApplication::translate("ObservationView", "%1 predicted")
        .arg(predicted.join(QStringLiteral(", ")));
}

void addObservationToCloudScene(const TargetObservation& o, const Intrinsics& k,
                                CloudScene& scene) {
    scene.targetMask.release();
    scene.plane.reset();
    if (!o.measured()) return;
    const CandidateExplanation* c = chosenCandidate(o);
    const cv::Mat& band = o.explanation.bandPassMask;
    if (c && !band.empty() && band.type() == CV_8UC1) {
        scene.targetMask = cv::Mat::zeros(band.size(), CV_8UC1);
        const cv::Rect box = c->bbox & cv::Rect(0, 0, band.cols, band.rows);
        band(box).copyTo(scene.targetMask(box));
    }
    TargetPlane plane;
    plane.centreMm = o.pose.translation();
    plane.normal = o.pose.linear().col(2).normalized();
    if (c && plane.centreMm.z() > 0.0)
        plane.sizeMm = std::max(c->bbox.width, c->bbox.height) * plane.centreMm.z() / k.fx;
    if (plane.centreMm.allFinite() && plane.normal.allFinite()) scene.plane = plane;
}

}  // namespace vgr::ui
