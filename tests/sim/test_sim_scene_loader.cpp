// Scene files: the built-in scenes load and match the paper's setups; bad files are refused
// with messages that name the file, the field and the problem.

#include "drivers/sim/CarBody.h"
#include "drivers/sim/Scene.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <set>

using namespace vgr;
using namespace vgr::sim;

namespace {

// A small valid scene; each bad case replaces one marked piece of it.
std::string sceneText(
    const std::string& camera = R"("fps": 30)",
    const std::string& motion =
        R"({"kind": "turntable", "center_mm": [0, 0], "radius_mm": 100, "period_s": 4})",
    const std::string& extraObject = "", const std::string& defaults = R"("track_target": "a")") {
    return R"({
  "name": "small",
  "camera": {)" +
           camera + R"(},
  "objects": [
    {"name": "a", "position_mm": [500, 0]},
    {"name": "b", "position_mm": [600, 0], "mount_height_mm": 50},
    {"name": "c", "position_mm": [700, 0]},
    {"name": "d", "mount_height_mm": 150, "motion": )" +
           motion + R"(})" + extraObject + R"(
  ],
  "defaults": {)" +
           defaults + R"(}
})";
}

}  // namespace

class SceneLoaderTest : public QObject {
    Q_OBJECT
  private slots:
    void validSmallScene() {
        const auto r = parseScene(sceneText(), "small.json");
        QVERIFY2(r.ok(), r.error().c_str());
        QCOMPARE(r->objects.size(), std::size_t(4));
        // A plate's pose is its top face: mount + thickness above the table.
        QCOMPARE(r->objects[1].pose.translation().z(), 52.0);
        const SceneObject& d = r->objects[3];
        QCOMPARE(d.motion.kind, MotionKind::Turntable);
        QCOMPARE(d.pose.translation().x(), 100.0);  // centre + radius at phase 0
        QCOMPARE(d.pose.translation().z(), 152.0);
        QCOMPARE(r->defaults.trackTarget, std::string("a"));
    }

    // A disc is a flat cylinder: its pose is its top face, like a plate's; its size is its
    // diameter twice and its thickness, and an ellipse is refused.
    void discShape() {
        const auto r = parseScene(
            sceneText(
                R"("fps": 30)",
                R"({"kind": "turntable", "center_mm": [0, 0], "radius_mm": 100, "period_s": 4})",
                R"(, {"name": "disc", "shape": "disc", "size_mm": [120, 120, 4], "mount_height_mm": 10, "position_mm": [0, 0]})"),
            "disc.json");
        QVERIFY2(r.ok(), r.error().c_str());
        const SceneObject& d = r->objects[4];
        QCOMPARE(d.shape, ObjectShape::Disc);
        QCOMPARE(d.pose.translation().z(), 14.0);
        const auto ellipse = parseScene(
            sceneText(
                R"("fps": 30)", R"({"kind": "static"})",
                R"(, {"name": "disc", "shape": "disc", "size_mm": [120, 100, 4], "position_mm": [0, 0]})"),
            "bad.json");
        QVERIFY(!ellipse.ok());
        QVERIFY2(ellipse.error().find("bad.json: objects[4].size_mm: out of range: a disc is "
                                      "[diameter, diameter, thickness]") != std::string::npos,
                 ellipse.error().c_str());
        const auto unknown =
            parseScene(sceneText(R"("fps": 30)", R"({"kind": "static"})",
                                 R"(, {"name": "cone", "shape": "cone", "position_mm": [0, 0]})"),
                       "bad.json");
        QVERIFY(!unknown.ok());
        QVERIFY2(unknown.error().find("expected one of: plate, car, disc") != std::string::npos,
                 unknown.error().c_str());
    }

    void badFiles_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("missing field")
            << QString::fromStdString(sceneText(
                   R"("fps": 30)", R"({"kind": "turntable", "center_mm": [0, 0], "period_s": 4})"))
            << "bad.json: objects[3].motion.radius_mm: missing required field";
        QTest::newRow("wrong type")
            << QString::fromStdString(sceneText(R"("fps": "thirty")"))
            << "bad.json: camera.fps: wrong type: expected a number, got a string";
        QTest::newRow("out of range")
            << QString::fromStdString(sceneText(
                   R"("fps": 30)",
                   R"({"kind": "turntable", "center_mm": [0, 0], "radius_mm": 100, "period_s": -2})"))
            << "bad.json: objects[3].motion.period_s: out of range: -2 must be in (0, 3600]";
        QTest::newRow("unknown key")
            << QString::fromStdString(sceneText(R"("fps": 30, "focal": 900)"))
            << "bad.json: camera.focal: unknown key";
        QTest::newRow("unknown enum")
            << QString::fromStdString(sceneText(R"("fps": 30)", R"({"kind": "spin"})"))
            << "bad.json: objects[3].motion.kind: unknown value 'spin' (expected one of: static, "
               "turntable, linear_actuator, scripted_path)";
        QTest::newRow("key of another motion kind")
            << QString::fromStdString(sceneText(
                   R"("fps": 30)",
                   R"({"kind": "turntable", "center_mm": [0, 0], "radius_mm": 100, "period_s": 4, "stroke_mm": 5})"))
            << "bad.json: objects[3].motion.stroke_mm: unknown key";
        QTest::newRow("wrong array length")
            << QString::fromStdString(sceneText(
                   R"("fps": 30)",
                   R"({"kind": "turntable", "center_mm": [0], "radius_mm": 100, "period_s": 4})"))
            << "bad.json: objects[3].motion.center_mm: wrong length: expected 2 numbers, got 1";
        QTest::newRow("bad waypoint")
            << QString::fromStdString(
                   sceneText(R"("fps": 30)",
                             R"({"kind": "scripted_path", "waypoints_mm": [[0, 0], [10, "x"]]})"))
            << "bad.json: objects[3].motion.waypoints_mm[1][1]: wrong type: expected a number, got "
               "a string";
        QTest::newRow("duplicate name")
            << QString::fromStdString(sceneText(R"("fps": 30)", R"({"kind": "static"})",
                                                R"(, {"name": "a", "position_mm": [0, 0]})"))
            << "bad.json: objects[4].name: duplicate name 'a'";
        QTest::newRow("unknown default target")
            << QString::fromStdString(sceneText(R"("fps": 30)", R"({"kind": "static"})", "",
                                                R"("track_target": "zz")"))
            << "bad.json: defaults.track_target: unknown object 'zz'";
        QTest::newRow("position with turntable")
            << QString::fromStdString(sceneText(
                   R"("fps": 30)",
                   R"({"kind": "turntable", "center_mm": [0, 0], "radius_mm": 100, "period_s": 4})",
                   R"(, {"name": "e", "position_mm": [1, 1], "motion": {"kind": "turntable", "center_mm": [0, 0], "radius_mm": 10, "period_s": 4}})"))
            << "bad.json: objects[4].position_mm: not allowed with this motion kind";
        QTest::newRow("integer expected")
            << QString::fromStdString(sceneText(R"("width": 640.5)"))
            << "bad.json: camera.width: wrong type: expected an integer, got a fractional number";
        QTest::newRow("syntax error")
            << QString("{\n  \"name\": \"x\",\n  \"objects\": [,]\n}")
            << "bad.json: line 3, column 15: not valid JSON: syntax error";
        QTest::newRow("top level not an object")
            << QString("[1, 2]")
            << "bad.json: (top level): wrong type: expected an object, got an array";
        QTest::newRow("distortion of the wrong length")
            << QString::fromStdString(sceneText(R"("distortion_left": [0.1, 0.0])"))
            << "bad.json: camera.distortion_left: wrong length: expected 5 numbers, got 2";
        QTest::newRow("right camera turned too far")
            << QString::fromStdString(sceneText(R"("right_offset": {"rpy_deg": [0, 8, 0]})"))
            << "bad.json: camera.right_offset.rpy_deg[1]: out of range";
        QTest::newRow("mount key unknown")
            << QString::fromStdString(sceneText(R"("mount": {"xyz": [0, 0, 0]})"))
            << "bad.json: camera.mount.xyz: unknown key";
        QTest::newRow("chessboard bigger than its plate")
            << QString::fromStdString(sceneText(
                   R"("fps": 30)", R"({"kind": "static"})",
                   R"(, {"name": "board", "position_mm": [0, 0], "surface": "chessboard", "board": {"inner_corners": [9, 6], "square_mm": 30}, "size_mm": [250, 240, 3]})"))
            << "bad.json: objects[4].size_mm: out of range: the chessboard needs at least 300";
        QTest::newRow("board on a printed plate")
            << QString::fromStdString(sceneText(
                   R"("fps": 30)", R"({"kind": "static"})",
                   R"(, {"name": "board", "position_mm": [0, 0], "board": {"square_mm": 30}})"))
            << "bad.json: objects[4].board: only for surface \"chessboard\"";
        QTest::newRow("fractional corner count")
            << QString::fromStdString(sceneText(
                   R"("fps": 30)", R"({"kind": "static"})",
                   R"(, {"name": "board", "position_mm": [0, 0], "surface": "chessboard", "board": {"inner_corners": [9.5, 6]}, "size_mm": [400, 300, 3]})"))
            << "bad.json: objects[4].board.inner_corners: out of range: whole numbers expected";
        QTest::newRow("missing objects")
            << QString(R"({"name": "x"})") << "bad.json: objects: missing required field";
    }

    void calibrationFieldsAreRead() {
        const auto r = parseScene(
            sceneText(
                R"("mount": {"position_mm": [60, -70, 40], "rpy_deg": [3, 0, 0]},
                         "distortion_left": [-0.1, 0.05, 0.001, 0, 0],
                         "right_offset": {"position_mm": [0, 1, 0], "rpy_deg": [0, 0.5, 0]})",
                R"({"kind": "turntable", "center_mm": [0, 0], "radius_mm": 100, "period_s": 4})",
                R"(, {"name": "board", "position_mm": [0, 0], "surface": "chessboard", "board": {"inner_corners": [7, 5], "square_mm": 40}, "size_mm": [340, 260, 3]})"),
            "calib.json");
        QVERIFY2(r.ok(), r.error().c_str());
        QVERIFY((r->camera.mount.translation() - Eigen::Vector3d(60, -70, 40)).norm() < 1e-12);
        QCOMPARE(r->camera.distortionLeft[0], -0.1);
        QCOMPARE(r->camera.distortionRight[0], 0.0);
        QVERIFY(r->camera.hasDistortion());
        QVERIFY((r->camera.rightInLeft().translation() - Eigen::Vector3d(90, 1, 0)).norm() < 1e-12);
        const SceneObject& board = r->objects[4];
        QCOMPARE(board.surface, Surface::Chessboard);
        QCOMPARE(board.board.cols, 7);
        QCOMPARE(board.board.squareMm, 40.0);
        // The first inner corner: 3 squares left of and 2 above the centre.
        QVERIFY(
            (chessboardInObject(board.board).translation() - Eigen::Vector3d(-120, -80, 0)).norm() <
            1e-12);
    }

    void badFiles() {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        const auto r = parseScene(text.toStdString(), "bad.json");
        QVERIFY(!r.ok());
        QVERIFY2(r.error().find(expected.toStdString()) != std::string::npos,
                 ("expected '" + expected.toStdString() + "' in:\n" + r.error()).c_str());
    }

    void allProblemsReportedAtOnce() {
        const auto r = parseScene(sceneText(R"("fps": 0, "baseline_mm": "wide")"), "two.json");
        QVERIFY(!r.ok());
        QVERIFY(r.error().find("two.json: camera.fps: out of range") != std::string::npos);
        QVERIFY(r.error().find("two.json: camera.baseline_mm: wrong type") != std::string::npos);
        QCOMPARE(std::count(r.error().begin(), r.error().end(), '\n'), 1L);
    }

    void fileErrorsNameTheFile() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("cell.json").toStdString();
        {
            std::ofstream out(path);
            out << sceneText(R"("fps": 30, "delivery_latency_s": 5)");
        }
        const auto r = loadSceneFile(path);
        QVERIFY(!r.ok());
        QVERIFY2(r.error().rfind(path + ": camera.delivery_latency_s: out of range", 0) == 0,
                 r.error().c_str());

        const auto missing = loadSceneFile(dir.filePath("none.json").toStdString());
        QVERIFY(!missing.ok());
        QVERIFY(missing.error().find("cannot open scene file") != std::string::npos);
        QVERIFY(missing.error().find("none.json") != std::string::npos);

        const auto neither = loadScene("paper-trackin");
        QVERIFY(!neither.ok());
        QVERIFY2(neither.error().find(
                     "neither a built-in scene (paper-tracking, contour-car, calibration-board)") !=
                     std::string::npos,
                 neither.error().c_str());
        QVERIFY(!loadBuiltinScene("nope").ok());
    }

    void paperTrackingMatchesTheExperiment() {
        const auto names = builtinSceneNames();
        QCOMPARE(names.size(), std::size_t(3));
        const auto r = loadScene("paper-tracking");
        QVERIFY2(r.ok(), r.error().c_str());
        const Scene& s = r.value();
        QCOMPARE(s.source, std::string("built-in:paper-tracking"));
        QCOMPARE(s.tableSurface, Surface::Plain);
        QCOMPARE(s.objects.size(), std::size_t(10));
        int onTable = 0, elevated = 0, turntable = 0, actuator = 0, scripted = 0;
        std::set<double> standHeights;
        for (const auto& o : s.objects) {
            QCOMPARE(o.shape, ObjectShape::Plate);
            QCOMPARE(o.surface, Surface::Printed);
            QCOMPARE(o.patternSeed, s.objects.front().patternSeed);  // identical look
            QVERIFY(o.sizeMm.x() >= 100.0 && o.sizeMm.x() <= 120.0);
            QVERIFY(o.sizeMm.y() >= 100.0 && o.sizeMm.y() <= 120.0);
            switch (o.motion.kind) {
                case MotionKind::Static:
                    if (o.mountHeightMm == 0.0)
                        ++onTable;
                    else {
                        ++elevated;
                        standHeights.insert(o.mountHeightMm);
                    }
                    break;
                case MotionKind::Turntable:
                    ++turntable;
                    QCOMPARE(o.mountHeightMm, 80.0);
                    QCOMPARE(o.motion.periodS, 4.0);
                    break;
                case MotionKind::LinearActuator:
                    ++actuator;
                    QCOMPARE(o.motion.periodS, 3.0);
                    QVERIFY(std::abs(o.motion.inclineRad) > 0.1);  // not parallel to the table
                    break;
                case MotionKind::ScriptedPath:
                    ++scripted;
                    QVERIFY(o.mountHeightMm >= 5.0 && o.mountHeightMm <= 10.0);  // thin Perspex
                    QCOMPARE(o.motion.speedMmS, 100.0);
                    QCOMPARE(o.name, s.defaults.trackTarget);
                    break;
            }
        }
        QCOMPARE(onTable, 3);
        QCOMPARE(elevated, 3);  // two stands and the bridge over the turntable
        QCOMPARE(standHeights.size(), std::size_t(3));
        QCOMPARE(turntable, 2);
        QCOMPARE(actuator, 1);
        QCOMPARE(scripted, 1);
        bool stepIsStatic = false;
        for (const auto& o : s.objects) {
            if (o.name == s.defaults.stepTarget) stepIsStatic = o.motion.kind == MotionKind::Static;
        }
        QVERIFY(stepIsStatic);
        // Looking straight down, 600-800 mm above the table.
        const Pose& tool = s.robot.initialToolInBase;
        QVERIFY(tool.linear().col(2).dot(Eigen::Vector3d::UnitZ()) < -0.999);
        QVERIFY(tool.translation().z() - s.tableHeightMm >= 600.0 &&
                tool.translation().z() - s.tableHeightMm <= 800.0);
        QCOMPARE(s.robot.latencyS, 0.030);
        QCOMPARE(s.camera.width, 640);
        QCOMPARE(s.camera.focalPx, 1000.0);
        QCOMPARE(s.camera.baselineMm, 90.0);
    }

    void contourCarHasAPathOverTheCar() {
        const auto r = loadScene("contour-car");
        QVERIFY2(r.ok(), r.error().c_str());
        const Scene& s = r.value();
        QCOMPARE(s.objects.size(), std::size_t(1));
        const SceneObject& car = s.objects[0];
        QCOMPARE(car.shape, ObjectShape::Car);
        QCOMPARE(car.surface, Surface::Printed);
        QVERIFY(s.defaults.hasContour);
        QCOMPARE(s.robot.latencyS, 0.030);
        // The contour end points lie on the car's surface (within 1 mm).
        for (const Eigen::Vector3d& p : {s.defaults.contourStartMm, s.defaults.contourEndMm}) {
            const Eigen::Vector3d local = car.pose.inverse() * p;
            const double h = CarBody::shapeHeight(local.x(), local.y(), car.sizeMm);
            QVERIFY2(std::abs(local.z() - h) < 1.0,
                     qPrintable(QString("%1 vs %2").arg(local.z()).arg(h)));
        }
        // From the bonnet (low) up to the roof (the highest part).
        QVERIFY(s.defaults.contourEndMm.z() > s.defaults.contourStartMm.z() + 40.0);
        QCOMPARE(s.defaults.contourEndMm.z(), 120.0);
    }
};

QTEST_GUILESS_MAIN(SceneLoaderTest)
#include "test_sim_scene_loader.moc"
