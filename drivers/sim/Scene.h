#pragma once
// A simulated cell described as data: table, objects and their motion, camera and robot.
// Loaded from JSON (see resources/scenes/README.md for the schema). Units: mm, degrees in the
// file, radians in memory; seconds.

#include "core/common/Status.h"
#include "core/geometry/Pose.h"
#include "core/stereo/StereoMatcherSettings.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace vgr::sim {

// A plate is a box, a disc a flat cylinder (size x = y = its diameter), a car a smooth height
// field over its footprint.
enum class ObjectShape { Plate, Car, Disc };
// printed = textured, stereo finds depth; plain = none; chessboard = a calibration board printed
// on the plate's top face (SceneObject::board).
enum class Surface { Printed, Plain, Chessboard };
enum class MotionKind { Static, Turntable, LinearActuator, ScriptedPath };

struct Motion {
    MotionKind kind = MotionKind::Static;
    // Turntable: the object rides at `radiusMm` from `centerMm` (base frame), phase in radians.
    Eigen::Vector3d centerMm = Eigen::Vector3d::Zero();
    double radiusMm = 0.0;
    double periodS = 4.0;
    double phaseRad = 0.0;
    // Linear actuator: extends `strokeMm` along `directionDeg` (yaw in the table plane) tilted up
    // by `inclineDeg`, and retracts, once per `periodS`.
    double strokeMm = 0.0;
    double directionRad = 0.0;
    double inclineRad = 0.0;
    // Scripted path: waypoints in the base frame, travelled at `speedMmS` along a smooth
    // (Catmull-Rom) curve through them, looping back to the first.
    std::vector<Eigen::Vector3d> waypointsMm;
    double speedMmS = 100.0;
    // Added: turntable sense of rotation (counter-clockwise seen from above by default) and
    // whether a scripted object turns to face along its path (else it keeps its yaw).
    bool clockwise = false;
    bool alignWithPath = false;
};

// A chessboard calibration target: inner corners and square size, printed centred on the top face
// of a plate, with a white margin around it.
struct ChessboardPrint {
    int cols = 9;  // inner corners per row
    int rows = 6;  // inner corners per column
    double squareMm = 30.0;
};

struct SceneObject {
    std::string name;
    ObjectShape shape = ObjectShape::Plate;
    Surface surface = Surface::Printed;
    Eigen::Vector3d sizeMm{110.0, 110.0, 2.0};  // length x, width y, thickness/height z
    Pose pose = Pose::Identity();  // at t = 0, base frame; the plate's (disc's) top face centre
                                   // (a car's footprint centre)
    double mountHeightMm = 0.0;    // height of the support under it (stand, Perspex, turntable)
    Motion motion;
    int patternSeed = 1;          // identical seeds give identical-looking objects
    double patternBlockMm = 3.0;  // added: size of the printed pattern's blocks
    ChessboardPrint board;        // with Surface::Chessboard
};

// The pose of the board's first inner corner in the object frame (top face centre), with the
// board's x along its rows of corners and y along its columns, as OpenCV numbers them.
Pose chessboardInObject(const ChessboardPrint& board);

struct CameraModel {
    int width = 640;
    int height = 480;
    double focalPx = 1000.0;
    double baselineMm = 90.0;
    double fps = 30.0;
    double disparityNoisePx = 0.08;   // 1-sigma; depth noise grows with z^2
    double falseMatchRate = 0.0005;   // fraction of pixels with a wrong, far correspondence
    double textureThreshold = 6.0;    // local contrast below which stereo finds no depth
    double deliveryLatencyS = 0.010;  // capture to delivery
    bool renderRight = true;
    // Added for calibration. The mount: the left camera's pose in the flange (identity: the
    // robot is commanded in the camera frame, as before). Lens distortion (OpenCV's k1, k2, p1,
    // p2, k3) of each image; the point cloud stays what a rectifying stereo camera delivers.
    // The right camera's offset: a small rotation and shift from its nominal place, `baselineMm`
    // along the left camera's x axis.
    Pose mount = Pose::Identity();
    std::array<double, 5> distortionLeft{};
    std::array<double, 5> distortionRight{};
    Pose rightOffset = Pose::Identity();
    // Where the cloud comes from: the ray-cast depth with a matcher's faults imitated (the
    // default), or the stereo pipeline run on the left and right images ("depth": "matched").
    bool matchedDepth = false;
    stereo::StereoMatcherSettings matcher;  // with matchedDepth
    // The right camera's pose in the left camera's frame.
    Pose rightInLeft() const;
    bool hasDistortion() const;
};

struct RobotModel {
    Pose initialToolInBase = Pose::Identity();
    Eigen::Vector3d workspaceMinMm{-800.0, -800.0, 100.0};
    Eigen::Vector3d workspaceMaxMm{800.0, 800.0, 1400.0};
    double maxLinearSpeedMmS = 1000.0;
    double maxLinearAccelMmS2 = 8000.0;
    double maxAngularSpeedRadS = 3.0;
    double maxAngularAccelRadS2 = 30.0;
    double latencyS = 0.030;  // command to start of motion
};

// Points in the image the scene file proposes for the operator's clicks.
struct SceneDefaults {
    std::string trackTarget;  // name of the object tracked by default
    std::string stepTarget;   // a static object for step tests
    Eigen::Vector3d contourStartMm = Eigen::Vector3d::Zero();  // base frame
    Eigen::Vector3d contourEndMm = Eigen::Vector3d::Zero();
    bool hasContour = false;
};

struct Scene {
    std::string name;
    std::string source;  // file name or "built-in:NAME", for messages
    double tableHeightMm = 0.0;
    Surface tableSurface = Surface::Plain;
    Eigen::Vector2d tableSizeMm{1600.0, 1200.0};
    Eigen::Vector2d tableCenterMm{600.0, 0.0};  // base frame x, y of the table's centre
    int tablePatternSeed = 0;                   // used when the table is printed
    std::string description;
    std::vector<SceneObject> objects;
    CameraModel camera;
    RobotModel robot;
    SceneDefaults defaults;
};

// Parses a scene; errors name the source, the field (as a JSON path) and what is wrong.
Result<Scene> parseScene(const std::string& jsonText, const std::string& sourceName);
Result<Scene> loadSceneFile(const std::string& path);
Result<Scene> loadBuiltinScene(const std::string& name);
std::vector<std::string> builtinSceneNames();
// A built-in name, or else a file path.
Result<Scene> loadScene(const std::string& nameOrFile);

}  // namespace vgr::sim
