#include "drivers/sim/CarBody.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vgr::sim {

namespace {

// 0 at x = a, 1 at x = b, smooth in between (a > b: the profile is written front to back).
double ramp(double a, double b, double x) {
    const double t = std::clamp((a - x) / (a - b), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

constexpr double kHoodLevel = 72.0;

}  // namespace

double CarBody::shapeHeight(double x, double y, const Eigen::Vector3d& sizeMm) {
    // The profile is drawn for a 400 x 180 x 120 mm car and scaled to the requested size.
    const double xs = x * 400.0 / sizeMm.x();
    const double ys = y * 180.0 / sizeMm.y();
    if (std::abs(xs) > 200.0 || std::abs(ys) > 90.0) return 0.0;
    // Centre line, front (x = +200) to back: bumper, bonnet, windscreen, roof, rear window, boot.
    const double profile = 40.0 + 22.0 * ramp(200.0, 175.0, xs) + 10.0 * ramp(175.0, 60.0, xs) +
                           48.0 * ramp(60.0, -5.0, xs) - 30.0 * ramp(-105.0, -160.0, xs) -
                           5.0 * ramp(-160.0, -195.0, xs);
    const double body = std::min(profile, kHoodLevel);
    const double cabin = std::max(profile - kHoodLevel, 0.0);
    const double ends = std::max(0.0, 1.0 - std::pow(std::abs(xs) / 200.0, 10.0));
    const double bodySides = std::max(0.0, 1.0 - std::pow(std::abs(ys) / 90.0, 8.0));
    const double cabinSides = std::max(0.0, 1.0 - std::pow(std::abs(ys) / 78.0, 4.0));
    const double h = (body * bodySides + cabin * cabinSides) * ends;
    return h * sizeMm.z() / 120.0;
}

CarBody::CarBody(const Eigen::Vector3d& sizeMm)
    : size_(sizeMm), halfLength_(0.5 * sizeMm.x()), halfWidth_(0.5 * sizeMm.y()) {
    // A 1 mm grid (or coarser for big cars) sampled once; bilinear lookups are much cheaper
    // than the analytic profile and give a known slope bound for the ray march.
    cellMm_ = std::max(1.0, std::max(sizeMm.x(), sizeMm.y()) / 800.0);
    inverseCell_ = 1.0 / cellMm_;
    columns_ = static_cast<int>(std::ceil(sizeMm.x() / cellMm_)) + 1;
    rows_ = static_cast<int>(std::ceil(sizeMm.y() / cellMm_)) + 1;
    grid_.resize(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_));
    for (int r = 0; r < rows_; ++r) {
        for (int c = 0; c < columns_; ++c) {
            const double x = -0.5 * sizeMm.x() + c * cellMm_;
            const double y = -0.5 * sizeMm.y() + r * cellMm_;
            grid_[static_cast<std::size_t>(r * columns_ + c)] =
                static_cast<float>(shapeHeight(x, y, sizeMm));
        }
    }
    // Slope of each grid cell, then the maximum over each tile's neighbourhood.
    tileMm_ = 8.0 * cellMm_;
    inverseTile_ = 1.0 / tileMm_;
    tileColumns_ = static_cast<int>(std::ceil(sizeMm.x() / tileMm_)) + 1;
    tileRows_ = static_cast<int>(std::ceil(sizeMm.y() / tileMm_)) + 1;
    std::vector<float> tileMax(static_cast<std::size_t>(tileColumns_ * tileRows_), 0.0f);
    for (int r = 0; r + 1 < rows_; ++r) {
        for (int c = 0; c + 1 < columns_; ++c) {
            const float* row0 = &grid_[static_cast<std::size_t>(r * columns_ + c)];
            const float* row1 = row0 + columns_;
            const double gx =
                std::max(std::abs(row0[1] - row0[0]), std::abs(row1[1] - row1[0])) / cellMm_;
            const double gy =
                std::max(std::abs(row1[0] - row0[0]), std::abs(row1[1] - row0[1])) / cellMm_;
            const int tc = static_cast<int>(c * cellMm_ / tileMm_);
            const int tr = static_cast<int>(r * cellMm_ / tileMm_);
            float& m = tileMax[static_cast<std::size_t>(tr * tileColumns_ + tc)];
            m = std::max(m, static_cast<float>(std::hypot(gx, gy)));
        }
    }
    tileSlope_.assign(tileMax.size(), 0.0f);
    for (int tr = 0; tr < tileRows_; ++tr) {
        for (int tc = 0; tc < tileColumns_; ++tc) {
            float m = 0.0f;
            for (int dr = -1; dr <= 1; ++dr) {
                for (int dc = -1; dc <= 1; ++dc) {
                    const int r = std::clamp(tr + dr, 0, tileRows_ - 1);
                    const int c = std::clamp(tc + dc, 0, tileColumns_ - 1);
                    m = std::max(m, tileMax[static_cast<std::size_t>(r * tileColumns_ + c)]);
                }
            }
            tileSlope_[static_cast<std::size_t>(tr * tileColumns_ + tc)] = 1.05f * m + 1e-3f;
        }
    }
    buildBoundTiles();
}

void CarBody::buildBoundTiles() {
    // The grid is bilinear, so its highest and lowest points over a tile are at grid corners;
    // corners on the tile's border count for both neighbours. The margin covers the march's
    // hit tolerance. Flat tiles give thin boxes, which project small and bound tightly.
    constexpr double kGroundMm = 0.5;
    constexpr double kMarginMm = 0.1;
    // Finer than the slope tiles: the march starts closer to the surface (on contour-car 4
    // cells measured 5-10 % faster than 8 and as fast as 2, whose splat costs more).
    constexpr int cellsPerTile = 4;
    for (int r0 = 0; r0 + 1 < rows_; r0 += cellsPerTile) {
        for (int c0 = 0; c0 + 1 < columns_; c0 += cellsPerTile) {
            const int r1 = std::min(r0 + cellsPerTile, rows_ - 1);
            const int c1 = std::min(c0 + cellsPerTile, columns_ - 1);
            float top = 0.0f, bottom = std::numeric_limits<float>::max();
            for (int r = r0; r <= r1; ++r) {
                for (int c = c0; c <= c1; ++c) {
                    top = std::max(top, grid_[static_cast<std::size_t>(r * columns_ + c)]);
                    bottom = std::min(bottom, grid_[static_cast<std::size_t>(r * columns_ + c)]);
                }
            }
            if (top <= kGroundMm) continue;
            BoundTile tile;
            tile.lo = Eigen::Vector3d(-halfLength_ + c0 * cellMm_ - kMarginMm,
                                      -halfWidth_ + r0 * cellMm_ - kMarginMm, bottom - kMarginMm);
            tile.hi = Eigen::Vector3d(-halfLength_ + c1 * cellMm_ + kMarginMm,
                                      -halfWidth_ + r1 * cellMm_ + kMarginMm, top + kMarginMm);
            boundTiles_.push_back(tile);
        }
    }
}

double CarBody::localSlope(double x, double y) const {
    const int c =
        std::clamp(static_cast<int>((x + halfLength_) * inverseTile_), 0, tileColumns_ - 1);
    const int r = std::clamp(static_cast<int>((y + halfWidth_) * inverseTile_), 0, tileRows_ - 1);
    return tileSlope_[static_cast<std::size_t>(r * tileColumns_ + c)];
}

Eigen::Vector3d CarBody::normal(double x, double y) const {
    const double e = cellMm_;
    const double fx = (x + halfLength_) * inverseCell_;
    const double fy = (y + halfWidth_) * inverseCell_;
    if (fx >= 1.0 && fy >= 1.0 && fx < columns_ - 2 && fy < rows_ - 2) {
        // The four samples one cell away share the fractional position: one index, four cells.
        const int c = static_cast<int>(fx), r = static_cast<int>(fy);
        const double ax = fx - c, ay = fy - r;
        auto bilinear = [&](int cc, int rr) {
            const float* row0 = &grid_[static_cast<std::size_t>(rr * columns_ + cc)];
            const float* row1 = row0 + columns_;
            return (1.0 - ay) * ((1.0 - ax) * row0[0] + ax * row0[1]) +
                   ay * ((1.0 - ax) * row1[0] + ax * row1[1]);
        };
        const double hx = (bilinear(c + 1, r) - bilinear(c - 1, r)) / (2.0 * e);
        const double hy = (bilinear(c, r + 1) - bilinear(c, r - 1)) / (2.0 * e);
        return Eigen::Vector3d(-hx, -hy, 1.0).normalized();
    }
    const double hx = (height(x + e, y) - height(x - e, y)) / (2.0 * e);
    const double hy = (height(x, y + e) - height(x, y - e)) / (2.0 * e);
    return Eigen::Vector3d(-hx, -hy, 1.0).normalized();
}

std::optional<double> CarBody::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                         double tMin, double tMax) const {
    // Clip the ray to the bounding box first.
    const Eigen::Vector3d lo(-0.5 * size_.x(), -0.5 * size_.y(), 0.0);
    const Eigen::Vector3d hi(0.5 * size_.x(), 0.5 * size_.y(), size_.z() * 1.01 + 0.1);
    double t0 = tMin, t1 = tMax;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-12) {
            if (o[a] < lo[a] || o[a] > hi[a]) return std::nullopt;
            continue;
        }
        const double inv = 1.0 / d[a];
        double ta = (lo[a] - o[a]) * inv, tb = (hi[a] - o[a]) * inv;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return std::nullopt;
    }
    // Sphere tracing for height fields: the surface cannot rise faster than the local slope
    // bound per mm sideways, so a step of gap / (descent rate + slope * lateral rate) cannot
    // pass through it. Steps stay within a tile, where that bound holds. Close to the surface
    // (gap below kSecantMm) sphere steps shrink geometrically, so secant steps finish the job,
    // bracketed by regula falsi if one goes through.
    const double lateral = std::sqrt(d.x() * d.x() + d.y() * d.y());
    const double descent = std::max(-d.z(), 0.0);
    const double maxStep = lateral > 1e-12 ? tileMm_ / lateral : 1e300;
    constexpr double kHitToleranceMm = 0.01;
    constexpr double kGroundMm = 0.5;
    constexpr double kSecantMm = 2.0;
    auto gapAt = [&](double t, double& h) {
        const Eigen::Vector3d p = o + t * d;
        h = height(p.x(), p.y());
        return p.z() - h;
    };
    // Reaching the ground at the body's feathered rim is a miss: the table is there.
    auto hitOrGround = [&](double t, double h) {
        return h > kGroundMm ? std::optional<double>(t) : std::nullopt;
    };
    double t = t0, tPrev = t0, gapPrev = -1.0;
    for (int i = 0; i < 200 && t <= t1; ++i) {
        double h;
        const double gap = gapAt(t, h);
        if (gap <= kHitToleranceMm) {
            if (gap >= -kHitToleranceMm || gapPrev < 0.0) return hitOrGround(t, h);
            // A secant step went through: the crossing lies in (tPrev, t).
            double a = tPrev, fa = gapPrev, b = t, fb = gap;
            for (int k = 0; k < 8; ++k) {
                const double m = a + (b - a) * fa / (fa - fb);
                const double fm = gapAt(m, h);
                if (std::abs(fm) <= kHitToleranceMm) return hitOrGround(m, h);
                if (fm > 0.0) {
                    a = m;
                    fa = fm;
                } else {
                    b = m;
                    fb = fm;
                }
            }
            return hitOrGround(b, h);
        }
        if (o.z() + t * d.z() < kGroundMm) return std::nullopt;
        double step;
        if (gap < kSecantMm && gapPrev > gap && t > tPrev) {
            step = gap * (t - tPrev) / (gapPrev - gap);
        } else {
            const Eigen::Vector3d p = o + t * d;
            step = gap / std::max(descent + localSlope(p.x(), p.y()) * lateral, 1e-9);
        }
        tPrev = t;
        gapPrev = gap;
        t += std::min(step, maxStep);
    }
    return std::nullopt;
}

}  // namespace vgr::sim
