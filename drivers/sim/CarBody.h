#pragma once
// A model car as a smooth height field over its footprint (hood, windscreen, roof, rear window,
// boot), for contour following. The car frame has its origin at the centre of the footprint,
// x forward (towards the bonnet), z up; the default shape is 400 x 180 x 120 mm and other sizes
// scale it.

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace vgr::sim {

class CarBody {
public:
    explicit CarBody(const Eigen::Vector3d& sizeMm);

    // Height above the footprint at (x, y) in the car frame; 0 outside the footprint.
    double height(double x, double y) const;
    Eigen::Vector3d normal(double x, double y) const;  // unit, car frame
    const Eigen::Vector3d& size() const { return size_; }

    // First hit of the ray origin + t * direction (car frame) with the body, t in (tMin, tMax).
    std::optional<double> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                    double tMin, double tMax) const;

    // The analytic profile the grid samples, for tests: height at (x, y) in the car frame.
    static double shapeHeight(double x, double y, const Eigen::Vector3d& sizeMm);

private:
    Eigen::Vector3d size_;
    double cellMm_;
    int columns_;
    int rows_;
    std::vector<float> grid_;  // heights at cell corners, row-major in y
    // Upper bound of the slope around each coarse tile (its 3 x 3 neighbourhood), so the ray
    // march takes long safe steps over the gentle bonnet and roof and short ones at the sides.
    double tileMm_;
    int tileColumns_;
    int tileRows_;
    std::vector<float> tileSlope_;
    double localSlope(double x, double y) const;
};

}  // namespace vgr::sim
