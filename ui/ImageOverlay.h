#pragma once
// What the image view draws over the left image, as plain view data in image pixels. The main
// window fills it from the newest observation; the view knows nothing about perception.

#include <QImage>
#include <QLineF>
#include <QPointF>
#include <QRectF>
#include <QString>

#include <opencv2/core/mat.hpp>

#include <optional>
#include <vector>

namespace vgr::ui {

struct OverlayBlob {
    int id = 0;
    QRectF bbox;
    QPointF centroid;
    double areaPx = 0.0;
    double score = 0.0;
    QString reason;  // why it was chosen or rejected
    bool chosen = false;
};

struct ImageOverlay {
    QImage bandPassMask;  // Format_Grayscale8, image size; non-zero = inside the height band
    std::vector<OverlayBlob> blobs;
    std::optional<QRectF> targetBox;  // the identified target (red border, Figure 11)
    std::optional<QPointF> targetCentroid;
    std::optional<QPointF> predicted;  // where the associator expected the target
    QLineF majorAxis;                  // measured axes through the centroid; null = none
    QLineF minorAxis;
    std::optional<QPointF> selectedPixel;  // the operator's pick (5×5 height sample)
    // Where the loops hold a target (the crosshair); the image centre when not known.
    std::optional<QPointF> holdPoint;
    std::optional<QPointF> contourStart;
    std::optional<QPointF> contourEnd;
    QString chosenReason;
};

// Which optional layers are drawn. The crosshair and the target border are always drawn.
struct OverlayLayers {
    bool bandPassMask = false;
    bool blobs = false;
    bool predicted = true;
    bool axes = true;
};

// A copy of a CV_8UC1 mask as an 8-bit grey QImage; a null image for anything else.
QImage maskToImage(const cv::Mat& mask);
// The left image (CV_8UC1 or CV_8UC3 BGR) as a QImage that owns its pixels.
QImage frameImageToQImage(const cv::Mat& image);

}  // namespace vgr::ui
