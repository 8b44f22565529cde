#include "core/perception/TargetAssociator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace vgr {

namespace {

CandidateExplanation explain(const BlobCandidate& c) {
    CandidateExplanation e;
    e.id = c.blob.id;
    e.bbox = c.blob.bbox;
    e.centroidPx = c.blob.centroidPx;
    e.areaPx = c.blob.areaPx;
    e.positionMm = c.positionMm;
    e.hasPosition = c.hasPosition;
    return e;
}

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, fmt, a, b, c);
    return buf;
}

bool labelAt(const cv::Mat& labels, cv::Point2i p, int label) {
    return p.x >= 0 && p.y >= 0 && p.x < labels.cols && p.y < labels.rows &&
           labels.at<int>(p.y, p.x) == label;
}

}  // namespace

double expectedAreaPx(const TrackPrediction& prediction, double depthMm) {
    if (depthMm <= 0.0 || prediction.referenceDepthMm <= 0.0) return prediction.referenceAreaPx;
    const double s = prediction.referenceDepthMm / depthMm;
    return prediction.referenceAreaPx * s * s;
}

AssociationResult associateByClick(const std::vector<BlobCandidate>& candidates, cv::Point2i click,
                                   const cv::Mat& labels,
                                   std::vector<CandidateExplanation>& explained) {
    AssociationResult r;
    explained.clear();
    int under = -1;
    int nearest = -1, second = -1;
    double d1 = std::numeric_limits<double>::infinity(), d2 = d1;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const auto& c = candidates[i];
        CandidateExplanation e = explain(c);
        e.distancePx = std::hypot(c.blob.centroidPx.x - click.x, c.blob.centroidPx.y - click.y);
        e.passedSize = e.passedHeight = e.passedPosition = c.hasPosition;
        e.cost = e.distancePx;
        e.reason = c.hasPosition ? format("centroid %.1f px from the click", e.distancePx)
                                 : "no valid depth at its centroid";
        explained.push_back(e);
        if (!c.hasPosition) continue;
        if (labelAt(labels, click, c.blob.label)) under = static_cast<int>(i);
        if (e.distancePx < d1) {
            second = nearest;
            d2 = d1;
            nearest = static_cast<int>(i);
            d1 = e.distancePx;
        } else if (e.distancePx < d2) {
            second = static_cast<int>(i);
            d2 = e.distancePx;
        }
    }
    if (under >= 0) {
        r.chosen = under;
        r.decision = "blob " + std::to_string(candidates[under].blob.id) + " lies under the click";
    } else if (nearest >= 0) {
        r.chosen = nearest;
        // Off every blob and about as near to two centroids: the click does not say which.
        r.ambiguous = second >= 0 && d2 < 1.25 * d1;
        r.decision = "blob " + std::to_string(candidates[nearest].blob.id) +
                     format(" has the centroid nearest the click (%.1f px)", d1);
        if (r.ambiguous)
            r.decision += ", but blob " + std::to_string(candidates[second].blob.id) +
                          format(" is nearly as near (%.1f px): click on the object", d2);
    } else {
        r.decision = "no blob in the height band at the click";
        return r;
    }
    r.identityShare = r.ambiguous ? 0.5 : 1.0;
    r.identityConfidence = r.identityShare;
    r.areaRatio = 1.0;
    explained[r.chosen].chosen = true;
    explained[r.chosen].likelihoodShare = r.identityShare;
    explained[r.chosen].reason = r.decision;
    return r;
}

AssociationResult associateByPrediction(const std::vector<BlobCandidate>& candidates,
                                        const TrackPrediction& pred, const PerceptionConfig& config,
                                        const cv::Mat& labels,
                                        std::vector<CandidateExplanation>& explained) {
    AssociationResult r;
    explained.clear();
    const auto& g = config.gates;
    const double maxRatio = 1.0 / std::clamp(config.sizeGateRatio, 0.05, 1.0);
    const double lnMax = std::log(maxRatio);
    // The prediction's uncertainty widens the gate, but never by more than the target's own size:
    // a hidden target must not be confused with an identical neighbour one object away.
    const double predictionAllowance = std::min(3.0 * pred.sigmaMm, pred.halfDiagonalMm);

    double likelihoodSum = 0.0;
    int best = -1, second = -1;
    double bestCost = std::numeric_limits<double>::infinity(), secondCost = bestCost;
    int merged = -1;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const auto& c = candidates[i];
        CandidateExplanation e = explain(c);
        if (!c.hasPosition) {
            e.reason = "no valid depth at its centroid";
            explained.push_back(e);
            continue;
        }
        const double expected = expectedAreaPx(pred, c.positionMm.z());
        e.areaRatio = expected > 0.0 ? c.blob.areaPx / expected : 0.0;
        // A partly hidden target's visible centroid moves toward its visible part. The three
        // allowances are independent errors and add in quadrature: their plain sum let a blob a
        // fifth of the target's size pass 180 mm from a coasted prediction, where an identical
        // neighbour may well be.
        const double occlusionShift = pred.halfDiagonalMm * std::clamp(1.0 - e.areaRatio, 0.0, 1.0);
        e.gateRadiusMm =
            std::sqrt(g.positionMm * g.positionMm + predictionAllowance * predictionAllowance +
                      occlusionShift * occlusionShift);
        e.distanceMm = (c.positionMm - pred.positionMm).head<2>().norm();
        const double dz = std::abs(c.positionMm.z() - pred.positionMm.z());
        e.passedPosition = e.distanceMm <= e.gateRadiusMm;
        e.passedHeight = dz <= g.heightMm;
        e.passedSize = e.areaRatio <= maxRatio && e.areaRatio >= g.minVisibleAreaRatio;
        const double sigma = e.gateRadiusMm / 3.0;
        const double positionCost = (e.distanceMm / sigma) * (e.distanceMm / sigma);
        const double heightCost = (dz / (g.heightMm / 3.0)) * (dz / (g.heightMm / 3.0));
        // Larger than the target counts against it; smaller is what occlusion does and is paid
        // for through the wider gate.
        const double sizeCost =
            e.areaRatio > 1.0 ? 9.0 * std::pow(std::log(e.areaRatio) / lnMax, 2) : 0.0;
        e.cost = positionCost + heightCost + sizeCost;

        if (!e.passedSize) {
            e.reason =
                format("size gate: area %.2f x the target's expected area (allowed %.2f..%.2f)",
                       e.areaRatio, g.minVisibleAreaRatio, maxRatio);
            if (e.areaRatio > maxRatio && e.passedHeight &&
                labelAt(labels, cv::Point2i(pred.lastCentroidPx), c.blob.label))
                merged = static_cast<int>(i);
        } else if (!e.passedPosition) {
            e.reason = format("position gate: %.1f mm from the prediction (gate %.1f mm)",
                              e.distanceMm, e.gateRadiusMm);
        } else if (!e.passedHeight) {
            e.reason = format("height gate: %.1f mm from the predicted height (gate %.1f mm)", dz,
                              g.heightMm);
        } else {
            e.reason = format("in all gates, cost %.2f (%.1f mm from the prediction, area x%.2f)",
                              e.cost, e.distanceMm, e.areaRatio);
            likelihoodSum += std::exp(-0.5 * e.cost);
            if (e.cost < bestCost) {
                second = best;
                secondCost = bestCost;
                best = static_cast<int>(i);
                bestCost = e.cost;
            } else if (e.cost < secondCost) {
                second = static_cast<int>(i);
                secondCost = e.cost;
            }
        }
        explained.push_back(e);
    }

    if (best < 0) {
        if (merged >= 0) {
            r.chosen = merged;
            r.ambiguous = true;
            r.merged = true;
            r.areaRatio = explained[merged].areaRatio;
            r.identityShare = 0.5;
            r.identityConfidence = 0.25;
            r.decision =
                "blob " + std::to_string(candidates[merged].blob.id) +
                format(
                    " covers the target's last position but is %.2f x its size: the target "
                    "has merged with a neighbour at the same height",
                    r.areaRatio);
            explained[merged].chosen = true;
            explained[merged].reason = r.decision;
            return r;
        }
        r.decision = candidates.empty() ? "no blob in the height band" : "no blob passes the gates";
        return r;
    }
    for (auto& e : explained)
        if (e.passedSize && e.passedPosition && e.passedHeight)
            e.likelihoodShare = std::exp(-0.5 * e.cost) / likelihoodSum;
    r.chosen = best;
    r.identityShare = explained[best].likelihoodShare;
    r.identityConfidence = r.identityShare * std::exp(-bestCost / 8.0);
    r.areaRatio = explained[best].areaRatio;
    r.ambiguous = r.identityShare < g.minIdentityShare;
    r.decision = "blob " + std::to_string(candidates[best].blob.id) +
                 format(" fits the prediction best (%.1f mm away, share %.2f)",
                        explained[best].distanceMm, r.identityShare);
    if (r.ambiguous)
        r.decision += ", but blob " + std::to_string(candidates[second].blob.id) +
                      format(" fits nearly as well (%.1f mm away, share %.2f): identity uncertain",
                             explained[second].distanceMm, explained[second].likelihoodShare);
    explained[best].chosen = true;
    explained[best].reason = r.decision;
    return r;
}

}  // namespace vgr
