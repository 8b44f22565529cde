#include "ui/CloudRenderer.h"

#include <QColor>

#include <Eigen/Geometry>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace vgr::ui {
namespace {

constexpr double kBackground[3] = {0.11, 0.118, 0.133};

bool isMeasured(const cv::Vec3f& p) {
    return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]) && p[2] > 0.0f;
}

// A poly data of vertices (one cell per point), optionally with a scalar per point.
void fillVertices(vtkPolyData* poly, const std::vector<cv::Vec3f>& points, vtkFloatArray* scalars) {
    vtkNew<vtkPoints> pts;
    pts->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
    vtkNew<vtkCellArray> verts;
    verts->AllocateExact(static_cast<vtkIdType>(points.size()),
                         static_cast<vtkIdType>(points.size()));
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(points.size()); ++i) {
        const cv::Vec3f& p = points[static_cast<size_t>(i)];
        pts->SetPoint(i, p[0], p[1], p[2]);
        verts->InsertNextCell(1, &i);
    }
    poly->SetPoints(pts);
    poly->SetVerts(verts);
    poly->GetPointData()->SetScalars(scalars);
    poly->Modified();
}

void fillPolyline(vtkPolyData* poly, const std::vector<Eigen::Vector3d>& points, bool closed) {
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> lines;
    for (const auto& p : points) pts->InsertNextPoint(p.x(), p.y(), p.z());
    const auto n = static_cast<vtkIdType>(points.size());
    if (n >= 2) {
        lines->InsertNextCell(closed ? n + 1 : n);
        for (vtkIdType i = 0; i < n; ++i) lines->InsertCellPoint(i);
        if (closed) lines->InsertCellPoint(0);
    }
    poly->SetPoints(pts);
    poly->SetLines(lines);
    poly->Modified();
}

// The values at the `lo` and `hi` percent ranks (reorders `values`; it must not be empty).
bool sameCamera(const Intrinsics& a, const Intrinsics& b) {
    return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
           a.cx == b.cx && a.cy == b.cy;
}

std::pair<double, double> percentileRange(std::vector<float>& values, int lo, int hi) {
    const auto at = [&values](int percent) {
        const auto it = values.begin() + static_cast<long>(values.size() * size_t(percent) / 100);
        std::nth_element(values.begin(), it, values.end());
        return double(*it);
    };
    return {at(lo), at(std::min(hi, 99))};
}

}  // namespace

struct CloudRenderer::Pipeline {
    vtkNew<vtkRenderWindow> window;
    vtkNew<vtkRenderer> renderer;

    vtkNew<vtkPolyData> cloud;
    vtkNew<vtkPolyDataMapper> cloudMapper;
    vtkNew<vtkActor> cloudActor;
    vtkNew<vtkLookupTable> depthColors;
    vtkNew<vtkScalarBarActor> depthBar;

    vtkNew<vtkPolyData> target;
    vtkNew<vtkPolyDataMapper> targetMapper;
    vtkNew<vtkActor> targetActor;

    vtkNew<vtkPlaneSource> plane;
    vtkNew<vtkPolyDataMapper> planeMapper;
    vtkNew<vtkActor> planeActor;
    vtkNew<vtkPolyData> normal;
    vtkNew<vtkPolyDataMapper> normalMapper;
    vtkNew<vtkActor> normalActor;

    vtkNew<vtkPolyData> frustum;
    vtkNew<vtkPolyDataMapper> frustumMapper;
    vtkNew<vtkActor> frustumActor;

    vtkNew<vtkPolyData> contour;
    vtkNew<vtkPolyDataMapper> contourMapper;
    vtkNew<vtkActor> contourActor;

    int pointCount = 0;
    int targetCount = 0;
    // The view frames itself on the next cloud with points: the first one, and the first one
    // after a driver change (frameNextCloud) or from a camera of other intrinsics. Otherwise
    // new frames keep the operator's rotation, zoom and pan.
    bool framePending = true;
    std::optional<Intrinsics> framedIntrinsics;
    // Until the operator rotates, zooms or pans, the view keeps the cloud framed as the camera
    // closes in or backs off (a 780 -> 600 mm approach otherwise leaves the cloud off centre and
    // too small); once they have, it is theirs until Reset view.
    bool operatorMovedView = false;
    double framedDepthMm = 0.0;
    double typicalDepthMm = 600.0;
    // What resetView frames: the bulk of the cloud and the camera, not its outliers. A real
    // stereo cloud has a few mismatches metres away; framing those shrinks the cloud to a dot.
    std::optional<std::array<double, 6>> viewBounds;

    Pipeline() {
        window->SetOffScreenRendering(1);
        window->SetMultiSamples(0);
        window->SetSize(640, 480);
        window->AddRenderer(renderer);
        renderer->SetBackground(kBackground[0], kBackground[1], kBackground[2]);

        depthColors->SetHueRange(0.0, 0.667);  // near = red, far = blue
        depthColors->Build();
        cloudMapper->SetInputData(cloud);
        cloudMapper->SetLookupTable(depthColors);
        cloudMapper->SetScalarModeToUsePointData();
        cloudMapper->ScalarVisibilityOn();
        cloudActor->SetMapper(cloudMapper);
        cloudActor->GetProperty()->SetPointSize(2.0f);
        renderer->AddActor(cloudActor);

        depthBar->SetLookupTable(depthColors);
        depthBar->SetTitle("z mm");
        depthBar->SetNumberOfLabels(4);
        depthBar->SetMaximumWidthInPixels(70);
        depthBar->SetMaximumHeightInPixels(260);
        depthBar->SetPosition(0.88, 0.08);
        depthBar->SetWidth(0.1);
        depthBar->SetHeight(0.5);
        depthBar->GetTitleTextProperty()->SetFontSize(12);
        depthBar->GetLabelTextProperty()->SetFontSize(11);
        depthBar->SetLabelFormat("%.0f");
        renderer->AddViewProp(depthBar);

        targetMapper->SetInputData(target);
        targetMapper->ScalarVisibilityOff();
        targetActor->SetMapper(targetMapper);
        targetActor->GetProperty()->SetColor(1.0, 0.25, 0.95);
        targetActor->GetProperty()->SetPointSize(4.0f);
        renderer->AddActor(targetActor);

        planeMapper->SetInputConnection(plane->GetOutputPort());
        planeActor->SetMapper(planeMapper);
        planeActor->GetProperty()->SetColor(1.0, 0.85, 0.2);
        planeActor->GetProperty()->SetOpacity(0.35);
        planeActor->VisibilityOff();
        renderer->AddActor(planeActor);
        normalMapper->SetInputData(normal);
        normalActor->SetMapper(normalMapper);
        normalActor->GetProperty()->SetColor(1.0, 0.85, 0.2);
        normalActor->GetProperty()->SetLineWidth(3.0f);
        normalActor->VisibilityOff();
        renderer->AddActor(normalActor);

        frustumMapper->SetInputData(frustum);
        frustumActor->SetMapper(frustumMapper);
        frustumActor->GetProperty()->SetColor(0.75, 0.78, 0.82);
        frustumActor->GetProperty()->SetLineWidth(1.5f);
        renderer->AddActor(frustumActor);

        contourMapper->SetInputData(contour);
        contourActor->SetMapper(contourMapper);
        contourActor->GetProperty()->SetColor(0.3, 1.0, 0.45);
        contourActor->GetProperty()->SetLineWidth(4.0f);
        renderer->AddActor(contourActor);
    }

    void setFrustum(const Intrinsics& k, double depthMm) {
        // Camera centre, the four image corners at `depthMm`, as line segments.
        const double xs[2] = {(0.0 - k.cx) / k.fx, (k.width - k.cx) / k.fx};
        const double ys[2] = {(0.0 - k.cy) / k.fy, (k.height - k.cy) / k.fy};
        vtkNew<vtkPoints> pts;
        pts->InsertNextPoint(0, 0, 0);
        const int order[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (const auto& c : order)
            pts->InsertNextPoint(xs[c[0]] * depthMm, ys[c[1]] * depthMm, depthMm);
        vtkNew<vtkCellArray> lines;
        for (vtkIdType i = 1; i <= 4; ++i) {
            const vtkIdType ray[2] = {0, i};
            lines->InsertNextCell(2, ray);
            const vtkIdType edge[2] = {i, i % 4 + 1};
            lines->InsertNextCell(2, edge);
        }
        frustum->SetPoints(pts);
        frustum->SetLines(lines);
        frustum->Modified();
    }
};

CloudRenderer::CloudRenderer() : p_(std::make_unique<Pipeline>()) {
    p_->setFrustum(Intrinsics{}, p_->typicalDepthMm);
}

CloudRenderer::~CloudRenderer() = default;

QColor CloudRenderer::backgroundColor() {
    return QColor::fromRgbF(float(kBackground[0]), float(kBackground[1]), float(kBackground[2]));
}

int CloudRenderer::displayStride(double measuredPoints) {
    return std::max(1, int(std::ceil(std::sqrt(measuredPoints / kMaxDisplayedPoints))));
}

void CloudRenderer::setScene(const CloudScene& scene) {
    std::vector<cv::Vec3f> points;
    std::vector<cv::Vec3f> targetPoints;
    vtkNew<vtkFloatArray> depth;
    double zMin = 0.0;
    double zMax = 0.0;
    const bool hasCloud =
        scene.frame && !scene.frame->cloud.empty() && scene.frame->cloud.type() == CV_32FC3;
    if (hasCloud) {
        const cv::Mat& cloud = scene.frame->cloud;
        const bool hasMask = !scene.targetMask.empty() && scene.targetMask.type() == CV_8UC1 &&
                             scene.targetMask.size() == cloud.size();
        // A regular grid keeps the organized structure visible when subsampling. Its pitch
        // comes from the measured points, not the image size: a stereo cloud has large holes
        // (no depth in the left band, none on plain surfaces), and sizing the grid for the
        // whole image would throw away most of what was measured.
        double total = 0.0;
        for (int y = 0; y < cloud.rows; ++y) {
            const auto* row = cloud.ptr<cv::Vec3f>(y);
            for (int x = 0; x < cloud.cols; ++x)
                if (isMeasured(row[x])) total += 1.0;
        }
        const int stride = displayStride(total);
        points.reserve(static_cast<size_t>(total / (stride * stride)) + 1);
        std::vector<float> xs;
        std::vector<float> ys;
        std::vector<float> zs;
        xs.reserve(points.capacity());
        ys.reserve(points.capacity());
        zs.reserve(points.capacity());
        std::vector<float> depthValues;
        depthValues.reserve(points.capacity());
        for (int y = 0; y < cloud.rows; y += stride) {
            const auto* row = cloud.ptr<cv::Vec3f>(y);
            const uchar* maskRow = hasMask ? scene.targetMask.ptr<uchar>(y) : nullptr;
            for (int x = 0; x < cloud.cols; x += stride) {
                if (!isMeasured(row[x])) continue;
                if (maskRow && maskRow[x]) {
                    targetPoints.push_back(row[x]);
                } else {
                    points.push_back(row[x]);
                    depthValues.push_back(row[x][2]);
                }
                // The colour range spans the whole scene, target included, so the table keeps
                // its colour whether or not the target is highlighted.
                zs.push_back(row[x][2]);
                xs.push_back(row[x][0]);
                ys.push_back(row[x][1]);
            }
        }
        depth->SetNumberOfValues(static_cast<vtkIdType>(depthValues.size()));
        for (vtkIdType i = 0; i < static_cast<vtkIdType>(depthValues.size()); ++i)
            depth->SetValue(i, depthValues[static_cast<size_t>(i)]);
        if (!zs.empty()) {
            // Colour range from the 2nd to the 98th percentile: a few outliers must not wash
            // out the depth differences that matter (plate against table).
            std::vector<float> sorted = zs;
            const auto lo = sorted.begin() + static_cast<long>(sorted.size() * 2 / 100);
            const auto hi = sorted.begin() + static_cast<long>(sorted.size() * 98 / 100);
            std::nth_element(sorted.begin(), lo, sorted.end());
            zMin = *lo;
            std::nth_element(sorted.begin(), hi, sorted.end());
            zMax = *hi;
            const auto mid = sorted.begin() + static_cast<long>(sorted.size() / 2);
            std::nth_element(sorted.begin(), mid, sorted.end());
            p_->typicalDepthMm = *mid;
            const auto [xLo, xHi] = percentileRange(xs, 1, 99);
            const auto [yLo, yHi] = percentileRange(ys, 1, 99);
            const auto [zLo, zHi] = percentileRange(zs, 1, 99);
            p_->viewBounds = std::array<double, 6>{xLo, xHi, yLo, yHi, zLo, zHi};
        } else {
            p_->viewBounds.reset();
        }
    } else {
        p_->viewBounds.reset();
    }
    if (zMax <= zMin) zMax = zMin + 1.0;
    fillVertices(p_->cloud, points, depth);
    p_->cloudMapper->SetScalarRange(zMin, zMax);
    p_->depthColors->SetTableRange(zMin, zMax);
    p_->depthBar->SetVisibility(!points.empty());
    fillVertices(p_->target, targetPoints, nullptr);
    p_->pointCount = static_cast<int>(points.size() + targetPoints.size());
    p_->targetCount = static_cast<int>(targetPoints.size());

    if (scene.plane) {
        const TargetPlane& pl = *scene.plane;
        const double h = pl.sizeMm / 2.0;
        p_->plane->SetOrigin(-h, -h, 0.0);
        p_->plane->SetPoint1(h, -h, 0.0);
        p_->plane->SetPoint2(-h, h, 0.0);
        p_->plane->SetCenter(pl.centreMm.x(), pl.centreMm.y(), pl.centreMm.z());
        p_->plane->SetNormal(pl.normal.x(), pl.normal.y(), pl.normal.z());
        fillPolyline(p_->normal,
                     {pl.centreMm, pl.centreMm + pl.normal.normalized() * 0.8 * pl.sizeMm}, false);
    }
    p_->planeActor->SetVisibility(scene.plane.has_value());
    p_->normalActor->SetVisibility(scene.plane.has_value());
    fillPolyline(p_->contour, scene.contourPathMm, false);
    p_->setFrustum(scene.intrinsics, std::max(100.0, p_->typicalDepthMm));

    // Re-framed when the bulk of the cloud moved by more than a tenth of its depth.
    constexpr double kReframeDepthChange = 0.1;
    const bool depthMoved =
        !p_->operatorMovedView &&
        std::abs(p_->typicalDepthMm - p_->framedDepthMm) > kReframeDepthChange * p_->framedDepthMm;
    if (p_->pointCount > 0 && (p_->framePending || depthMoved || !p_->framedIntrinsics ||
                               !sameCamera(*p_->framedIntrinsics, scene.intrinsics))) {
        resetView();
        p_->framedIntrinsics = scene.intrinsics;
    }
}

void CloudRenderer::frameNextCloud() { p_->framePending = true; }

void CloudRenderer::setSize(QSize size) {
    p_->window->SetSize(std::max(size.width(), 16), std::max(size.height(), 16));
}

QSize CloudRenderer::size() const {
    const int* s = p_->window->GetSize();
    return {s[0], s[1]};
}

void CloudRenderer::resetView() {
    vtkCamera* camera = p_->renderer->GetActiveCamera();
    const double d = p_->typicalDepthMm;
    // Three-quarter view from above (y is down) and to the side of the real camera, so that
    // depth reads as height: the plate stands off the table, the frustum is visible.
    camera->SetFocalPoint(0.0, 0.0, 0.75 * d);
    camera->SetPosition(0.55 * d, -0.75 * d, -0.05 * d);
    camera->SetViewUp(0.0, -1.0, 0.0);
    camera->OrthogonalizeViewUp();
    if (p_->viewBounds) {
        std::array<double, 6> bounds = *p_->viewBounds;
        p_->renderer->ResetCamera(bounds.data());
    } else {
        p_->renderer->ResetCamera();
    }
    // ResetCamera fits a bounding sphere, which leaves a wide margin around a flat cloud.
    camera->Dolly(1.25);
    p_->renderer->ResetCameraClippingRange();
    p_->operatorMovedView = false;
    p_->framedDepthMm = d;
    // Reset before any cloud arrived: the first cloud still frames itself.
    p_->framePending = p_->pointCount == 0;
}

void CloudRenderer::rotate(double azimuthDeg, double elevationDeg) {
    vtkCamera* camera = p_->renderer->GetActiveCamera();
    camera->Azimuth(azimuthDeg);
    camera->Elevation(elevationDeg);
    camera->OrthogonalizeViewUp();
    p_->renderer->ResetCameraClippingRange();
    p_->operatorMovedView = true;
}

void CloudRenderer::zoom(double factor) {
    if (!(factor > 0.0) || !std::isfinite(factor)) return;
    p_->renderer->GetActiveCamera()->Dolly(factor);
    p_->renderer->ResetCameraClippingRange();
    p_->operatorMovedView = true;
}

void CloudRenderer::pan(double dxPixels, double dyPixels) {
    vtkCamera* camera = p_->renderer->GetActiveCamera();
    double position[3];
    double focal[3];
    double up[3];
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    camera->GetViewUp(up);
    const Eigen::Vector3d pos(position[0], position[1], position[2]);
    const Eigen::Vector3d foc(focal[0], focal[1], focal[2]);
    const Eigen::Vector3d viewUp = Eigen::Vector3d(up[0], up[1], up[2]).normalized();
    const Eigen::Vector3d forward = (foc - pos).normalized();
    const Eigen::Vector3d right = forward.cross(viewUp).normalized();
    const double distance = (foc - pos).norm();
    const int heightPx = std::max(1, p_->window->GetSize()[1]);
    const double mmPerPixel =
        2.0 * distance * std::tan(camera->GetViewAngle() * M_PI / 360.0) / heightPx;
    // Moving the camera against the drag makes the scene follow the mouse.
    const Eigen::Vector3d shift = (-dxPixels * right + dyPixels * viewUp) * mmPerPixel;
    const Eigen::Vector3d newPosition = pos + shift;
    const Eigen::Vector3d newFocal = foc + shift;
    camera->SetPosition(newPosition.data());
    camera->SetFocalPoint(newFocal.data());
    p_->renderer->ResetCameraClippingRange();
    p_->operatorMovedView = true;
}

QImage CloudRenderer::render() {
    p_->window->Render();
    const int* s = p_->window->GetSize();
    const int w = s[0];
    const int h = s[1];
    vtkNew<vtkUnsignedCharArray> pixels;
    p_->window->GetPixelData(0, 0, w - 1, h - 1, 0, pixels);
    if (pixels->GetNumberOfTuples() != vtkIdType(w) * h || pixels->GetNumberOfComponents() != 3)
        return {};
    QImage image(w, h, QImage::Format_RGB888);
    const unsigned char* data = pixels->GetPointer(0);
    // VTK rows start at the bottom.
    for (int y = 0; y < h; ++y)
        std::copy_n(data + size_t(h - 1 - y) * size_t(w) * 3, size_t(w) * 3, image.scanLine(y));
    return image;
}

int CloudRenderer::displayedPointCount() const { return p_->pointCount; }
int CloudRenderer::displayedTargetPointCount() const { return p_->targetCount; }

std::optional<QPointF> CloudRenderer::project(const Eigen::Vector3d& pointMm) const {
    vtkRenderer* r = p_->renderer;
    r->SetWorldPoint(pointMm.x(), pointMm.y(), pointMm.z(), 1.0);
    r->WorldToDisplay();
    double display[3];
    r->GetDisplayPoint(display);
    const int h = p_->window->GetSize()[1];
    if (!std::isfinite(display[0]) || !std::isfinite(display[1])) return std::nullopt;
    return QPointF(display[0], h - 1 - display[1]);
}

}  // namespace vgr::ui
