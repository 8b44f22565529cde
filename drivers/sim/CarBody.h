#pragma once
// A model car as a smooth height field over its footprint (hood, windscreen, roof, rear window,
// boot), for contour following. The car frame has its origin at the centre of the footprint,
// x forward (towards the bonnet), z up; the default shape is 400 x 180 x 120 mm and other sizes
// scale it.

#include <Eigen/Core>

#include <algorithm>
#include <optional>
#include <vector>

namespace vgr::sim {

class CarBody {
  public:
    explicit CarBody(const Eigen::Vector3d& sizeMm);

    // Height above the footprint at (x, y) in the car frame; 0 outside the footprint. Inline:
    // the ray march calls it several times per pixel.
    double height(double x, double y) const {
        const double fx = (x + halfLength_) * inverseCell_;
        const double fy = (y + halfWidth_) * inverseCell_;
        if (fx < 0.0 || fy < 0.0 || fx > columns_ - 1 || fy > rows_ - 1) return 0.0;
        const int c = std::min(static_cast<int>(fx), columns_ - 2);
        const int r = std::min(static_cast<int>(fy), rows_ - 2);
        const double ax = fx - c, ay = fy - r;
        const float* row0 = &grid_[static_cast<std::size_t>(r * columns_ + c)];
        const float* row1 = row0 + columns_;
        return (1.0 - ay) * ((1.0 - ax) * row0[0] + ax * row0[1]) +
               ay * ((1.0 - ax) * row1[0] + ax * row1[1]);
    }
    Eigen::Vector3d normal(double x, double y) const;  // unit, car frame
    const Eigen::Vector3d& size() const { return size_; }

    // First hit of the ray origin + t * direction (car frame) with the body, t in (tMin, tMax).
    std::optional<double> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                    double tMin, double tMax) const;

    // A coarse bound of the body: the footprint cut into square tiles, each with the lowest
    // and highest points of the surface over it. A ray that hits the body at (x, y) passes through
    // the box of the tile holding (x, y), so the tiles' projected boxes bound where and how near a
    // camera can see the body. Tiles whose surface stays at the feathered ground level
    // (which the march counts as a miss) are left out.
    struct BoundTile {
        Eigen::Vector3d lo;
        Eigen::Vector3d hi;
    };
    const std::vector<BoundTile>& boundTiles() const { return boundTiles_; }

    // The analytic profile the grid samples, for tests: height at (x, y) in the car frame.
    static double shapeHeight(double x, double y, const Eigen::Vector3d& sizeMm);

  private:
    Eigen::Vector3d size_;
    double halfLength_;
    double halfWidth_;
    double cellMm_;
    double inverseCell_;
    int columns_;
    int rows_;
    std::vector<float> grid_;  // heights at cell corners, row-major in y
    // Upper bound of the slope around each coarse tile (its 3 x 3 neighbourhood), so the ray
    // march takes long safe steps over the gentle bonnet and roof and short ones at the sides.
    double tileMm_;
    double inverseTile_;
    int tileColumns_;
    int tileRows_;
    std::vector<float> tileSlope_;
    std::vector<BoundTile> boundTiles_;
    double localSlope(double x, double y) const;
    void buildBoundTiles();
};

}  // namespace vgr::sim
