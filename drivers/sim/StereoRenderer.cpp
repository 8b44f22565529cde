#include "drivers/sim/StereoRenderer.h"

#include "drivers/sim/RayEntry.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace vgr::sim {

namespace {

constexpr double kFloorBelowTableMm = 750.0;
constexpr float kTableAlbedo = 0.45f;
constexpr float kFloorAlbedo = 0.22f;
constexpr float kPlainAlbedo = 0.80f;
constexpr float kEdgeAlbedo = 0.55f;  // the cut edges of a plate
constexpr int kMatchWindow = 5;       // block-matching window, pixels
constexpr double kDepthEdgePx = 3.0;  // disparity jump inside a window that breaks matching
constexpr double kOcclusionTolerancePx = 1.0;
constexpr double kSensorNoiseGrey = 1.2;
constexpr int kNoiseMargin = 64;

// Light from above, a little from the side, so tilted faces shade differently.
const Eigen::Vector3d kLightInBase = Eigen::Vector3d(0.25, 0.15, 1.0).normalized();

float lambert(const Eigen::Vector3d& normalInBase, float albedo) {
    const double c = std::max(0.0, normalInBase.dot(kLightInBase));
    return static_cast<float>(255.0 * albedo * (0.3 + 0.7 * c));
}

// The image rectangle of a box's eight corners (lo..hi in the box frame, seen through
// `boxInView`), over the corners in front of the camera, and how many are not.
struct ProjectedBox {
    int behind = 0;
    double minU = std::numeric_limits<double>::max(), maxU = -minU, minV = minU, maxV = -minU;
    double minZ = std::numeric_limits<double>::max();
};

ProjectedBox projectBox(const Intrinsics& k, const Pose& boxInView, const Eigen::Vector3d& lo,
                        const Eigen::Vector3d& hi) {
    ProjectedBox b;
    for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                                     (c & 4) ? hi.z() : lo.z());
        const Eigen::Vector3d p = boxInView * corner;
        if (p.z() <= kNearMm) {
            ++b.behind;
            continue;
        }
        const double pu = k.fx * p.x() / p.z() + k.cx;
        const double pv = k.fy * p.y() / p.z() + k.cy;
        b.minU = std::min(b.minU, pu);
        b.maxU = std::max(b.maxU, pu);
        b.minV = std::min(b.minV, pv);
        b.maxV = std::max(b.maxV, pv);
        b.minZ = std::min(b.minZ, p.z());
    }
    return b;
}

}  // namespace

struct StereoRenderer::ObjectLook {
    std::optional<PrintedPattern> pattern;
    std::optional<CarBody> car;
    std::optional<ChessboardPrint> board;
};

namespace {

constexpr float kBoardBlack = 0.06f;
constexpr float kBoardWhite = 0.85f;

// The printed chessboard at a point of the plate's top face (object frame, mm): inner corners
// centred on the face, one square beyond them each side, a white margin around.
float chessboardAlbedo(const ChessboardPrint& b, double x, double y) {
    const double x0 = -0.5 * (b.cols + 1) * b.squareMm;
    const double y0 = -0.5 * (b.rows + 1) * b.squareMm;
    const int ix = static_cast<int>(std::floor((x - x0) / b.squareMm));
    const int iy = static_cast<int>(std::floor((y - y0) / b.squareMm));
    if (ix < 0 || iy < 0 || ix > b.cols || iy > b.rows) return kBoardWhite;
    return (ix + iy) % 2 == 0 ? kBoardBlack : kBoardWhite;
}

}  // namespace

Intrinsics intrinsicsOf(const CameraModel& camera) {
    Intrinsics k;
    k.width = camera.width;
    k.height = camera.height;
    k.fx = k.fy = camera.focalPx;
    k.cx = 0.5 * (camera.width - 1);
    k.cy = 0.5 * (camera.height - 1);
    k.baselineMm = camera.baselineMm;
    return k;
}

StereoRenderer::StereoRenderer(const Scene& scene)
    : scene_(scene), intrinsics_(intrinsicsOf(scene.camera)) {
    const int w = intrinsics_.width, h = intrinsics_.height;
    rayX_.resize(static_cast<std::size_t>(w));
    rayY_.resize(static_cast<std::size_t>(h));
    for (int u = 0; u < w; ++u)
        rayX_[static_cast<std::size_t>(u)] = (u - intrinsics_.cx) / intrinsics_.fx;
    for (int v = 0; v < h; ++v)
        rayY_[static_cast<std::size_t>(v)] = (v - intrinsics_.cy) / intrinsics_.fy;
    for (const auto& o : scene_.objects) {
        auto look = std::make_unique<ObjectLook>();
        if (o.surface == Surface::Printed)
            look->pattern.emplace(o.patternSeed, o.sizeMm.x(), o.sizeMm.y(), o.patternBlockMm);
        if (o.shape == ObjectShape::Car) look->car.emplace(o.sizeMm);
        if (o.surface == Surface::Chessboard) look->board = o.board;
        looks_.push_back(std::move(look));
    }
    if (scene_.tableSurface == Surface::Printed) {
        tablePattern_.emplace(scene_.tablePatternSeed, scene_.tableSizeMm.x(),
                              scene_.tableSizeMm.y());
    }
    if (scene_.camera.hasDistortion()) {
        distortionMaps(scene_.camera.distortionLeft, distortLeftX_, distortLeftY_);
        distortionMaps(scene_.camera.distortionRight, distortRightX_, distortRightY_);
    }
    sensorNoise_.create(h + kNoiseMargin, w + kNoiseMargin, CV_32F);
    cv::RNG noiseRng(0x0015e5e0ULL);
    noiseRng.fill(sensorNoise_, cv::RNG::NORMAL, 0.0, kSensorNoiseGrey);
}

StereoRenderer::~StereoRenderer() = default;

void StereoRenderer::distortionMaps(const std::array<double, 5>& coefficients, cv::Mat& mapX,
                                    cv::Mat& mapY) const {
    // For each pixel of the distorted image, the pixel of the ideal (pinhole) render it shows.
    const int w = intrinsics_.width, h = intrinsics_.height;
    const cv::Matx33d k(intrinsics_.fx, 0.0, intrinsics_.cx, 0.0, intrinsics_.fy, intrinsics_.cy,
                        0.0, 0.0, 1.0);
    std::vector<cv::Point2f> distorted;
    distorted.reserve(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u)
            distorted.emplace_back(static_cast<float>(u), static_cast<float>(v));
    std::vector<cv::Point2f> ideal;
    cv::undistortPoints(
        distorted, ideal, k, cv::Mat(coefficients), cv::noArray(), k,
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 20, 1e-6));
    mapX.create(h, w, CV_32F);
    mapY.create(h, w, CV_32F);
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            const cv::Point2f& p = ideal[static_cast<std::size_t>(v) * w + u];
            mapX.at<float>(v, u) = p.x;
            mapY.at<float>(v, u) = p.y;
        }
}

bool StereoRenderer::CastPoses::matches(const Pose& view, const std::vector<Pose>& objects) const {
    if (!valid || objects.size() != objectPoses.size()) return false;
    if (view.matrix() != viewInBase.matrix()) return false;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        if (objects[i].matrix() != objectPoses[i].matrix()) return false;
    }
    return true;
}

void StereoRenderer::CastPoses::remember(const Pose& view, const std::vector<Pose>& objects) {
    viewInBase = view;
    objectPoses = objects;
    valid = true;
}

void StereoRenderer::castBackground(const Pose& viewInBase, cv::Mat& depth, cv::Mat& shade,
                                    cv::Mat& textured) const {
    const Eigen::Matrix3d& r = viewInBase.linear();
    const Eigen::Vector3d o = viewInBase.translation();
    const double tableZ = scene_.tableHeightMm;
    const double floorZ = tableZ - kFloorBelowTableMm;
    const Eigen::Vector2d half = 0.5 * scene_.tableSizeMm;
    const Eigen::Vector2d centre = scene_.tableCenterMm;
    const float tableShade = lambert(Eigen::Vector3d::UnitZ(), kTableAlbedo);
    const float floorShade = lambert(Eigen::Vector3d::UnitZ(), kFloorAlbedo);
    for (int v = 0; v < depth.rows; ++v) {
        float* dRow = depth.ptr<float>(v);
        float* sRow = shade.ptr<float>(v);
        std::uint8_t* tRow = textured.ptr<std::uint8_t>(v);
        const double yn = rayY_[static_cast<std::size_t>(v)];
        const Eigen::Vector3d rowDir = r.col(1) * yn + r.col(2);
        for (int u = 0; u < depth.cols; ++u) {
            const Eigen::Vector3d dir = rowDir + r.col(0) * rayX_[static_cast<std::size_t>(u)];
            dRow[u] = 0.0f;
            sRow[u] = 0.0f;
            tRow[u] = 0;
            if (dir.z() >= -1e-9) continue;  // looking at or above the horizon: nothing
            const double tTable = (tableZ - o.z()) / dir.z();
            if (tTable > kNearMm) {
                const Eigen::Vector2d p = o.head<2>() + tTable * dir.head<2>() - centre;
                if (std::abs(p.x()) <= half.x() && std::abs(p.y()) <= half.y()) {
                    dRow[u] = static_cast<float>(tTable);
                    if (tablePattern_) {
                        sRow[u] =
                            lambert(Eigen::Vector3d::UnitZ(), tablePattern_->albedo(p.x(), p.y()));
                        tRow[u] = 1;
                    } else {
                        sRow[u] = tableShade;
                    }
                    continue;
                }
            }
            const double tFloor = (floorZ - o.z()) / dir.z();
            if (tFloor > kNearMm) {
                dRow[u] = static_cast<float>(tFloor);
                sRow[u] = floorShade;
            }
        }
    }
}

void StereoRenderer::castObject(std::size_t index, const Pose& viewInBase, const Pose& objectInBase,
                                cv::Mat& depth, cv::Mat& shade, cv::Mat& textured) {
    const SceneObject& object = scene_.objects[index];
    const ObjectLook& look = *looks_[index];
    const Pose viewInObject = objectInBase.inverse() * viewInBase;
    const Pose objectInView = viewInObject.inverse();
    const Eigen::Matrix3d& a = viewInObject.linear();
    const Eigen::Vector3d origin = viewInObject.translation();
    const Eigen::Matrix3d& objectToBase = objectInBase.linear();

    // Local bounding box: a plate or a disc hangs below its top face, a car stands on its
    // footprint.
    const Eigen::Vector3d size = object.sizeMm;
    const bool car = object.shape == ObjectShape::Car;
    const Eigen::Vector3d lo(-0.5 * size.x(), -0.5 * size.y(), car ? 0.0 : -size.z());
    const Eigen::Vector3d hi(0.5 * size.x(), 0.5 * size.y(), car ? size.z() * 1.01 + 0.1 : 0.0);

    // Screen-space bounding box of the eight corners; conservative if any is behind the camera.
    int u0 = 0, u1 = depth.cols - 1, v0 = 0, v1 = depth.rows - 1;
    const ProjectedBox box = projectBox(intrinsics_, objectInView, lo, hi);
    if (box.behind == 8) return;
    if (box.behind == 0) {
        u0 = std::max(u0, static_cast<int>(std::floor(box.minU)) - 1);
        u1 = std::min(u1, static_cast<int>(std::ceil(box.maxU)) + 1);
        v0 = std::max(v0, static_cast<int>(std::floor(box.minV)) - 1);
        v1 = std::min(v1, static_cast<int>(std::ceil(box.maxV)) + 1);
    }
    if (u0 > u1 || v0 > v1) return;
    if (look.car) {
        nearestCarDepth(*look.car, objectInView, cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1));
    }

    // Rows are independent (each writes only its own row; the scene, the look and the car's
    // bound depths are read only), so a car is cast in two halves at once, the lower one on
    // the renderer's helper thread: its ray march is what keeps the contour scene's camera under
    // its frame rate on one core.
    const auto castRows = [&](int first, int last) {
        for (int v = first; v <= last; ++v) {
            float* dRow = depth.ptr<float>(v);
            float* sRow = shade.ptr<float>(v);
            std::uint8_t* tRow = textured.ptr<std::uint8_t>(v);
            const Eigen::Vector3d rowDir = a.col(1) * rayY_[static_cast<std::size_t>(v)] + a.col(2);
            for (int u = u0; u <= u1; ++u) {
                // The view-frame ray has z = 1, so the ray parameter is the depth.
                const Eigen::Vector3d d = rowDir + a.col(0) * rayX_[static_cast<std::size_t>(u)];
                const double current =
                    dRow[u] > 0.0f ? dRow[u] : std::numeric_limits<double>::max();
                if (look.car) {
                    const double nearest = carNearest_.at<float>(v, u);
                    if (!(nearest < current))
                        continue;  // no tile of the body on this ray, or behind
                    const auto t =
                        look.car->intersect(origin, d, std::max(kNearMm, nearest), current);
                    if (!t) continue;
                    const Eigen::Vector3d p = origin + *t * d;
                    const float albedo =
                        look.pattern ? look.pattern->albedo(p.x(), p.y()) : kPlainAlbedo;
                    dRow[u] = static_cast<float>(*t);
                    sRow[u] = lambert(objectToBase * look.car->normal(p.x(), p.y()), albedo);
                    tRow[u] = look.pattern ? 1 : 0;
                    continue;
                }
                double tNear = 0.0;
                Eigen::Vector3d n;
                if (!enterFlatObject(object, origin, d, current, tNear, n)) continue;
                const bool top = n.z() > 0.5;
                float albedo = kEdgeAlbedo;
                bool isTextured = false;
                if (top) {
                    if (look.pattern) {
                        const Eigen::Vector3d p = origin + tNear * d;
                        albedo = look.pattern->albedo(p.x(), p.y());
                        isTextured = true;
                    } else if (look.board) {
                        // The mean over 4x4 rays across the pixel: the squares' edges are
                        // area-sampled as a lens and sensor would, so corners keep their
                        // sub-pixel position.
                        float sum = 0.0f;
                        for (int sv = 0; sv < 4; ++sv)
                            for (int su = 0; su < 4; ++su) {
                                const Eigen::Vector3d ds =
                                    d + a.col(0) * ((su - 1.5) * 0.25 / intrinsics_.fx) +
                                    a.col(1) * ((sv - 1.5) * 0.25 / intrinsics_.fy);
                                const double ts = -origin.z() / ds.z();
                                const Eigen::Vector3d ps = origin + ts * ds;
                                sum += chessboardAlbedo(*look.board, ps.x(), ps.y());
                            }
                        albedo = sum / 16.0f;
                        isTextured = true;
                    } else {
                        albedo = kPlainAlbedo;
                    }
                }
                dRow[u] = static_cast<float>(tNear);
                sRow[u] = lambert(objectToBase * n, albedo);
                tRow[u] = isTextured ? 1 : 0;
            }
        }
    };
    // A plate covers few pixels and casts in microseconds: a hand-over would cost more than it
    // saves.
    if (look.car && v1 - v0 >= 16) {
        const int middle = v0 + (v1 - v0) / 2;
        if (!rowWorker_) rowWorker_ = std::make_unique<WorkerThread>();
        const std::function<void()> lower = [&] { castRows(middle + 1, v1); };
        rowWorker_->start(lower);
        castRows(v0, middle);
        rowWorker_->wait();
    } else {
        castRows(v0, v1);
    }
}

void StereoRenderer::nearestCarDepth(const CarBody& car, const Pose& carInView,
                                     const cv::Rect& region) {
    // Each tile's box splats its nearest depth over its projected bounding box; a ray that
    // hits the body passes through the box of the tile it hits, so the march may start there
    // and rays outside every box skip the body. A box reaching behind the camera bounds
    // nothing: those rays start at the camera as before.
    carNearest_.create(intrinsics_.height, intrinsics_.width, CV_32F);
    cv::Mat nearest = carNearest_(region);
    nearest.setTo(std::numeric_limits<float>::infinity());
    constexpr double kStartMarginMm = 0.01;  // float rounding of the stored depth
    for (const CarBody::BoundTile& tile : car.boundTiles()) {
        const ProjectedBox box = projectBox(intrinsics_, carInView, tile.lo, tile.hi);
        if (box.behind > 0) {
            nearest.setTo(static_cast<float>(kNearMm));
            return;
        }
        const int u0 = std::max(region.x, static_cast<int>(std::floor(box.minU)) - 1);
        const int u1 = std::min(region.br().x - 1, static_cast<int>(std::ceil(box.maxU)) + 1);
        const int v0 = std::max(region.y, static_cast<int>(std::floor(box.minV)) - 1);
        const int v1 = std::min(region.br().y - 1, static_cast<int>(std::ceil(box.maxV)) + 1);
        const float start = static_cast<float>(std::max(kNearMm, box.minZ - kStartMarginMm));
        for (int v = v0; v <= v1; ++v) {
            float* row = carNearest_.ptr<float>(v);
            for (int u = u0; u <= u1; ++u) row[u] = std::min(row[u], start);
        }
    }
}

std::optional<StereoRenderer::SurfaceHit> StereoRenderer::castRay(
    const Pose& cameraInBase, const std::vector<Pose>& objectPoses,
    const Eigen::Vector3d& directionInCamera) const {
    double best = std::numeric_limits<double>::max();
    Eigen::Vector3d normalInBase = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d o = cameraInBase.translation();
    const Eigen::Vector3d dir = cameraInBase.linear() * directionInCamera;
    if (dir.z() < -1e-9) {
        const double tTable = (scene_.tableHeightMm - o.z()) / dir.z();
        const Eigen::Vector2d p = o.head<2>() + tTable * dir.head<2>() - scene_.tableCenterMm;
        const bool onTable = std::abs(p.x()) <= 0.5 * scene_.tableSizeMm.x() &&
                             std::abs(p.y()) <= 0.5 * scene_.tableSizeMm.y();
        const double t =
            onTable ? tTable : (scene_.tableHeightMm - kFloorBelowTableMm - o.z()) / dir.z();
        if (t > kNearMm) best = t;
    }
    for (std::size_t i = 0; i < scene_.objects.size() && i < objectPoses.size(); ++i) {
        const SceneObject& object = scene_.objects[i];
        const Pose viewInObject = objectPoses[i].inverse() * cameraInBase;
        const Eigen::Vector3d origin = viewInObject.translation();
        const Eigen::Vector3d d = viewInObject.linear() * directionInCamera;
        if (looks_[i]->car) {
            const auto t = looks_[i]->car->intersect(origin, d, kNearMm, best);
            if (!t) continue;
            const Eigen::Vector3d p = origin + *t * d;
            best = *t;
            normalInBase = objectPoses[i].linear() * looks_[i]->car->normal(p.x(), p.y());
            continue;
        }
        double tNear = 0.0;
        Eigen::Vector3d n;
        if (!enterFlatObject(object, origin, d, best, tNear, n)) continue;
        best = tNear;
        normalInBase = objectPoses[i].linear() * n;
    }
    if (best == std::numeric_limits<double>::max()) return std::nullopt;
    SurfaceHit hit;
    hit.depthMm = best * directionInCamera.z();
    hit.normalInCamera = cameraInBase.linear().transpose() * normalInBase;
    return hit;
}

void StereoRenderer::castView(const Pose& viewInBase, const std::vector<Pose>& objectPoses,
                              cv::Mat& depth, cv::Mat& shade, cv::Mat& textured) {
    depth.create(intrinsics_.height, intrinsics_.width, CV_32F);
    shade.create(intrinsics_.height, intrinsics_.width, CV_32F);
    textured.create(intrinsics_.height, intrinsics_.width, CV_8U);
    castBackground(viewInBase, depth, shade, textured);
    for (std::size_t i = 0; i < scene_.objects.size() && i < objectPoses.size(); ++i) {
        castObject(i, viewInBase, objectPoses[i], depth, shade, textured);
    }
}

void StereoRenderer::matchability(cv::Mat& valid) {
    const int w = intrinsics_.width, h = intrinsics_.height;
    const double fb = intrinsics_.fx * intrinsics_.baselineMm;
    const cv::Size window(kMatchWindow, kMatchWindow);

    // Texture: the matcher needs local contrast inside its window.
    cv::boxFilter(shadeLeft_, scratchA_, CV_32F, window);
    cv::multiply(shadeLeft_, shadeLeft_, squares_);
    cv::boxFilter(squares_, scratchB_, CV_32F, window);
    const float minVariance =
        static_cast<float>(scene_.camera.textureThreshold * scene_.camera.textureThreshold);

    disparity_.create(h, w, CV_32F);
    for (int v = 0; v < h; ++v) {
        const float* z = depthLeft_.ptr<float>(v);
        float* d = disparity_.ptr<float>(v);
        for (int u = 0; u < w; ++u) d[u] = z[u] > 0.0f ? static_cast<float>(fb / z[u]) : 0.0f;
    }
    // Depth edges: a window straddling a jump in disparity matches neither side.
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, window);
    cv::Mat& dMax = disparityMax_;
    cv::Mat& dMin = disparityMin_;
    cv::dilate(disparity_, dMax, kernel);
    cv::erode(disparity_, dMin, kernel);

    valid.create(h, w, CV_8U);
    std::vector<float>& rightNearest = rightNearest_;
    rightNearest.resize(static_cast<std::size_t>(w));
    for (int v = 0; v < h; ++v) {
        const float* d = disparity_.ptr<float>(v);
        const float* mean = scratchA_.ptr<float>(v);
        const float* meanSq = scratchB_.ptr<float>(v);
        const float* hiRow = dMax.ptr<float>(v);
        const float* loRow = dMin.ptr<float>(v);
        const std::uint8_t* tex = texturedLeft_.ptr<std::uint8_t>(v);
        std::uint8_t* ok = valid.ptr<std::uint8_t>(v);

        // Left-right occlusion: splat each left pixel into the right image and keep the
        // nearest (largest disparity) per right column; a left pixel behind that is hidden
        // from the right camera. Neighbours on one surface fill the columns between them.
        std::fill(rightNearest.begin(), rightNearest.end(), 0.0f);
        for (int u = 0; u < w; ++u) {
            if (d[u] <= 0.0f) continue;
            double a = u - d[u], b = a;
            if (u + 1 < w && d[u + 1] > 0.0f && std::abs(d[u + 1] - d[u]) < 1.0f)
                b = u + 1 - d[u + 1];
            if (a > b) std::swap(a, b);
            const int c0 = std::max(0, static_cast<int>(std::floor(a + 0.5)));
            const int c1 = std::min(w - 1, static_cast<int>(std::floor(b + 0.5)));
            for (int c = c0; c <= c1; ++c) {
                rightNearest[static_cast<std::size_t>(c)] =
                    std::max(rightNearest[static_cast<std::size_t>(c)], d[u]);
            }
        }
        for (int u = 0; u < w; ++u) {
            ok[u] = 0;
            if (!tex[u] || d[u] <= 0.0f) continue;
            if (meanSq[u] - mean[u] * mean[u] < minVariance) continue;
            if (hiRow[u] - loRow[u] > kDepthEdgePx) continue;
            const double ur = u - d[u];
            const int c = static_cast<int>(std::floor(ur + 0.5));
            if (c < 0 || c >= w) continue;  // outside the right image: no correspondence
            if (rightNearest[static_cast<std::size_t>(c)] > d[u] + kOcclusionTolerancePx) continue;
            ok[u] = 1;
        }
    }
}

void StereoRenderer::toImage(const cv::Mat& shade, cv::RNG& rng, cv::Mat& image) {
    const int ox = rng.uniform(0, kNoiseMargin);
    const int oy = rng.uniform(0, kNoiseMargin);
    const cv::Mat noise = sensorNoise_(cv::Rect(ox, oy, shade.cols, shade.rows));
    cv::add(shade, noise, noisyShade_);
    noisyShade_.convertTo(image, CV_8U);  // saturating, rounded
}

void StereoRenderer::render(const Pose& cameraInBase, const std::vector<Pose>& objectPoses,
                            std::uint64_t noiseSeed, bool renderRight, Frame& frame) {
    cv::RNG rng(noiseSeed);
    // The true views depend on the poses only: a camera holding still over a still scene
    // reuses them (the noise below is drawn anew every frame).
    if (!leftCast_.matches(cameraInBase, objectPoses)) {
        castView(cameraInBase, objectPoses, depthLeft_, shadeLeft_, texturedLeft_);
        leftCast_.remember(cameraInBase, objectPoses);
    }
    toImage(shadeLeft_, rng, frame.left);
    if (renderRight) {
        // The matcher's right view: rectified, `baselineMm` along the left camera's x axis.
        Pose rightInBase = cameraInBase;
        rightInBase.translation() += cameraInBase.linear().col(0) * intrinsics_.baselineMm;
        if (!rightCast_.matches(rightInBase, objectPoses)) {
            castView(rightInBase, objectPoses, depthRight_, shadeRight_, texturedRight_);
            rightCast_.remember(rightInBase, objectPoses);
        }
        if (scene_.camera.rightOffset.matrix() == Pose::Identity().matrix()) {
            toImage(shadeRight_, rng, frame.right);
        } else {
            // The right image as its camera really stands, turned and shifted a little.
            const Pose actualRightInBase = cameraInBase * scene_.camera.rightInLeft();
            if (!actualRightCast_.matches(actualRightInBase, objectPoses)) {
                castView(actualRightInBase, objectPoses, depthActualRight_, shadeActualRight_,
                         texturedActualRight_);
                actualRightCast_.remember(actualRightInBase, objectPoses);
            }
            toImage(shadeActualRight_, rng, frame.right);
        }
    } else {
        frame.right.release();
    }
    if (!distortLeftX_.empty()) {
        cv::Mat distorted;
        cv::remap(frame.left, distorted, distortLeftX_, distortLeftY_, cv::INTER_LINEAR,
                  cv::BORDER_REPLICATE);
        frame.left = distorted;
        if (!frame.right.empty()) {
            cv::Mat distortedRight;  // its own buffer: `distorted` is the left image now
            cv::remap(frame.right, distortedRight, distortRightX_, distortRightY_, cv::INTER_LINEAR,
                      cv::BORDER_REPLICATE);
            frame.right = distortedRight;
        }
    }

    matchability(valid_);
    const int w = intrinsics_.width, h = intrinsics_.height;
    const double fb = intrinsics_.fx * intrinsics_.baselineMm;
    const double sigma = scene_.camera.disparityNoisePx;
    frame.cloud.create(h, w, CV_32FC3);
    for (int v = 0; v < h; ++v) {
        const float* d = disparity_.ptr<float>(v);
        const std::uint8_t* ok = valid_.ptr<std::uint8_t>(v);
        cv::Vec3f* out = frame.cloud.ptr<cv::Vec3f>(v);
        const double yn = rayY_[static_cast<std::size_t>(v)];
        for (int u = 0; u < w; ++u) {
            if (!ok[u]) {
                out[u] = cv::Vec3f(0.0f, 0.0f, 0.0f);
                continue;
            }
            const double measured = std::max(d[u] + (sigma > 0.0 ? rng.gaussian(sigma) : 0.0), 0.5);
            const double z = fb / measured;
            out[u] = cv::Vec3f(static_cast<float>(rayX_[static_cast<std::size_t>(u)] * z),
                               static_cast<float>(yn * z), static_cast<float>(z));
        }
    }
    // False correspondences: a wrong match at a much smaller disparity, far behind the scene.
    const double expected = scene_.camera.falseMatchRate * w * h;
    const int count = static_cast<int>(std::floor(expected * rng.uniform(0.5, 1.5) + 0.5));
    for (int i = 0; i < count; ++i) {
        const int u = rng.uniform(0, w), v = rng.uniform(0, h);
        const float dTrue = disparity_.at<float>(v, u);
        const double base = dTrue > 0.0f ? dTrue : fb / 3000.0;
        const double z = fb / (base * rng.uniform(0.05, 0.4));
        frame.cloud.at<cv::Vec3f>(v, u) = cv::Vec3f(
            static_cast<float>(rayX_[static_cast<std::size_t>(u)] * z),
            static_cast<float>(rayY_[static_cast<std::size_t>(v)] * z), static_cast<float>(z));
    }
}

}  // namespace vgr::sim
