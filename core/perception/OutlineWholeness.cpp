#include "core/perception/OutlineWholeness.h"

#include "core/perception/CloudPreprocessor.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace vgr {

OutlineSurroundings surroundingsOf(const PartialViewInput& in, const PartialViewSettings& settings,
                                   int ringPx) {
    OutlineSurroundings out;
    out.ringPx = std::max(ringPx, 1);
    out.blobAreaPx = in.blob.areaPx;
    if (!in.cloud || !in.labels || in.labels->empty()) return out;
    const cv::Rect image(0, 0, in.labels->cols, in.labels->rows);
    const cv::Rect grown(in.blob.bbox.x - out.ringPx, in.blob.bbox.y - out.ringPx,
                         in.blob.bbox.width + 2 * out.ringPx, in.blob.bbox.height + 2 * out.ringPx);
    const cv::Rect roi = grown & image;
    out.touchesBorder = roi != grown;
    if (roi.empty()) return out;

    cv::Mat blob, ring, withDepth(roi.size(), CV_8UC1), nearEdge;
    cv::compare((*in.labels)(roi), in.blob.label, blob, cv::CMP_EQ);
    for (int y = 0; y < roi.height; ++y) {
        const auto* points = in.cloud->ptr<cv::Vec3f>(roi.y + y) + roi.x;
        auto* valid = withDepth.ptr<std::uint8_t>(y);
        for (int x = 0; x < roi.width; ++x) valid[x] = pointIsValid(points[x], in.zMaxMm) ? 255 : 0;
    }
    const auto square = [](int r) {
        return cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1));
    };
    cv::dilate(blob, ring, square(out.ringPx));
    // Pixels next to a surface with depth (the blob, a twin, an occluder) see its edge in the
    // left image: no texture cue there.
    cv::dilate(withDepth | blob, nearEdge, square(std::max(settings.textureMarginPx, 2)));
    const double nearLimit = in.bandCentreMm - in.bandHalfWidthMm;
    for (int y = 0; y < roi.height; ++y) {
        const auto* inRing = ring.ptr<std::uint8_t>(y);
        const auto* onBlob = blob.ptr<std::uint8_t>(y);
        const auto* valid = withDepth.ptr<std::uint8_t>(y);
        const auto* byAnEdge = nearEdge.ptr<std::uint8_t>(y);
        const auto* points = in.cloud->ptr<cv::Vec3f>(roi.y + y) + roi.x;
        for (int x = 0; x < roi.width; ++x) {
            if (!inRing[x] || onBlob[x]) continue;
            if (valid[x]) {
                if (points[x][2] < nearLimit) ++out.nearerPx;
            } else if (in.left && !byAnEdge[x] &&
                       isTextured(*in.left, roi.x + x, roi.y + y, settings.minTextureStdGrey)) {
                ++out.texturedNoDepthPx;
            }
        }
    }
    return out;
}

}  // namespace vgr
