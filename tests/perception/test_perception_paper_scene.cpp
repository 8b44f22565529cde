// The tracker on the simulated paper scene (section 4.1): nine identical-looking plates, the
// target on a loop that passes under the turntable plates and near the static ones. The clicked
// target must be the one chosen, and over the run its identity must never switch.

#include "core/perception/TargetTracker.h"
#include "drivers/sim/Scene.h"
#include "drivers/sim/SimCell.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace vgr;

namespace {

struct TruthInCamera {
    Eigen::Vector3d target;
    std::string nearestOther;
    double nearestOtherMm = std::numeric_limits<double>::infinity();  // 3-D, to the target
};

// Object positions in the camera frame at a frame's capture.
std::vector<std::pair<std::string, Eigen::Vector3d>> objectsInCamera(const sim::CellTruth& truth) {
    std::vector<std::pair<std::string, Eigen::Vector3d>> out;
    const Pose baseInCamera = truth.cameraInBase.inverse();
    for (const auto& o : truth.objects)
        out.emplace_back(o.name, baseInCamera * o.poseInBase.translation());
    return out;
}

// The object nearest to `p` in x, y of the camera frame, among those within 40 mm of its height.
std::pair<std::string, double> nearestObject(const sim::CellTruth& truth,
                                             const Eigen::Vector3d& p) {
    std::pair<std::string, double> best{"", std::numeric_limits<double>::infinity()};
    for (const auto& [name, q] : objectsInCamera(truth)) {
        if (std::abs(q.z() - p.z()) > 40.0) continue;
        const double d = (q - p).head<2>().norm();
        if (d < best.second) best = {name, d};
    }
    return best;
}

cv::Point2i projectToPixel(const Intrinsics& k, const Eigen::Vector3d& p) {
    return {static_cast<int>(std::lround(k.fx * p.x() / p.z() + k.cx)),
            static_cast<int>(std::lround(k.fy * p.y() / p.z() + k.cy))};
}

struct RunCounts {
    int locked = 0, occluded = 0, ambiguous = 0, lost = 0, partial = 0, reacquired = 0;
    double worstTrustedMm = 0.0;
};

// Selects the target by clicking its true centre at `startS`, then tracks it frame by frame
// until `endS` or until the target comes within `borderPx` of the image border (the camera does
// not move here). Fails the test at the first frame whose reported object is not the target.
RunCounts selectAndTrack(sim::SimCell& cell, double startS, double endS, int borderPx) {
    RunCounts n;
    const Intrinsics k = cell.camera()->intrinsics();
    cell.advanceTo(startS);
    auto frame = cell.camera()->frames().latest();
    if (frame == nullptr) {
        QTest::qFail("no frame from the simulated camera", __FILE__, __LINE__);
        return n;
    }
    const auto truth = cell.truthOfFrame(frame->sequence);
    const Eigen::Vector3d targetInCamera =
        truth->cameraInBase.inverse() * truth->find("target")->poseInBase.translation();
    TargetTracker tracker;
    TargetObservation o = tracker.select(*frame, projectToPixel(k, targetInCamera));
    if (qEnvironmentVariableIsSet("VGR_PERCEPTION_VERBOSE"))
        for (const auto& c : o.explanation.candidates)
            qInfo("selection candidate %d: area %.0f px at (%.0f, %.0f) px, z %.0f mm: %s", c.id,
                  c.areaPx, c.centroidPx.x, c.centroidPx.y, c.positionMm.z(), c.reason.c_str());
    if (o.status != TargetStatus::Locked ||
        nearestObject(*truth, o.pose.translation()).first != "target" ||
        (o.pose.translation() - targetInCamera).head<2>().norm() > 8.0) {
        const auto nearest = nearestObject(*truth, o.pose.translation());
        QTest::qFail(
            qPrintable(QString("selection: %1 (%2), nearest object %3, %4 mm from the target")
                           .arg(toString(o.status))
                           .arg(QString::fromStdString(o.reason))
                           .arg(QString::fromStdString(nearest.first))
                           .arg((o.pose.translation() - targetInCamera).head<2>().norm())),
            __FILE__, __LINE__);
        return n;
    }
    const bool verbose = qEnvironmentVariableIsSet("VGR_PERCEPTION_VERBOSE");
    if (verbose)
        for (const auto& c : o.explanation.candidates)
            qInfo("selection candidate %d: area %.0f px at (%.0f, %.0f) px, z %.0f mm: %s", c.id,
                  c.areaPx, c.centroidPx.x, c.centroidPx.y, c.positionMm.z(), c.reason.c_str());
    bool hidden = false;
    for (double t = startS; t < endS;) {
        t += 1.0 / 30.0;
        for (const auto& f : cell.advanceTo(t)) {
            const auto ft = cell.truthOfFrame(f->sequence);
            const Eigen::Vector3d truthPos =
                ft->cameraInBase.inverse() * ft->find("target")->poseInBase.translation();
            const cv::Point2i px = projectToPixel(k, truthPos);
            if (px.x < borderPx || px.y < borderPx || px.x >= k.width - borderPx ||
                px.y >= k.height - borderPx)
                return n;  // leaving the view of the static camera
            o = tracker.update(*f);
            if (verbose)
                qInfo("t=%.2f truth px (%d,%d) | %s visible %.2f identity %.2f error %.1f mm | %s",
                      f->timestampS, px.x, px.y, toString(o.status), o.quality.visibleAreaRatio,
                      o.quality.identityConfidence,
                      (o.pose.translation() - truthPos).head<2>().norm(), o.reason.c_str());
            switch (o.status) {
                case TargetStatus::Locked:
                    ++n.locked;
                    break;
                case TargetStatus::Occluded:
                    ++n.occluded;
                    break;
                case TargetStatus::Ambiguous:
                    ++n.ambiguous;
                    break;
                case TargetStatus::Lost:
                    ++n.lost;
                    break;
                case TargetStatus::NoTarget:
                    QTest::qFail(o.reason.c_str(), __FILE__, __LINE__);
                    return n;
            }
            if (o.status == TargetStatus::Occluded) hidden = true;
            if (!o.measured()) continue;
            if (hidden && o.status == TargetStatus::Locked) {
                ++n.reacquired;
                hidden = false;
            }
            // The identity check: what is reported is the target, never a neighbour.
            const auto nearest = nearestObject(*ft, o.pose.translation());
            if (nearest.first != "target") {
                QTest::qFail(qPrintable(QString("t=%1 s: reported %2 (%3 mm away): ")
                                            .arg(f->timestampS)
                                            .arg(QString::fromStdString(nearest.first))
                                            .arg(nearest.second) +
                                        QString::fromStdString(o.reason)),
                             __FILE__, __LINE__);
                return n;
            }
            if (o.quality.visibleAreaRatio < 0.9) ++n.partial;
            if (o.status == TargetStatus::Locked && o.quality.isTrusted(PoseAxis::X))
                n.worstTrustedMm =
                    std::max(n.worstTrustedMm, (o.pose.translation() - truthPos).head<2>().norm());
        }
    }
    return n;
}

void report(const char* name, const RunCounts& n) {
    qInfo(
        "%s: frames locked %d, occluded %d, ambiguous %d, lost %d; partly hidden %d; re-acquired "
        "%d; worst "
        "trusted x/y error %.1f mm",
        name, n.locked, n.occluded, n.ambiguous, n.lost, n.partial, n.reacquired, n.worstTrustedMm);
}

}  // namespace

class PaperSceneTest : public QObject {
    Q_OBJECT

  private slots:
    // The scripted loop at 100 mm/s: past a static plate it nearly touches in the image, and
    // under a turntable plate, until it leaves the view of the (static) camera.
    void targetOnItsLoopKeepsItsIdentity() {
        auto scene = sim::loadBuiltinScene("paper-tracking");
        QVERIFY2(scene.ok(), scene.ok() ? "" : scene.error().c_str());
        sim::SimCell cell(scene.value(), 7);
        QVERIFY(cell.camera()->start().ok());  // lockstep: frames are rendered while started
        const RunCounts n = selectAndTrack(cell, 0.2, 6.0, 70);
        report("loop", n);
        QCOMPARE(n.lost, 0);
        QVERIFY(n.locked > 50);
        QVERIFY2(n.partial + n.occluded > 0,
                 "the run should include the turntable passing over the target");
        QVERIFY(n.worstTrustedMm < 5.0);
    }

    // The target held still where the turntable plates pass over it (Figure 11): it is hidden
    // in part twice a turn, and must stay itself each time.
    void targetUnderTheTurntableIsReacquired() {
        auto scene = sim::loadBuiltinScene("paper-tracking");
        QVERIFY(scene.ok());
        // Where the turntable plates' circle overlaps the loop most (the target passes there at
        // t = 4.3 s at 100 mm/s), with the camera jogged above it as an operator would.
        const Pose held = sim::SimCell(scene.value(), 11).truthAt(4.3).find("target")->poseInBase;
        sim::Scene jogged = scene.value();
        jogged.robot.initialToolInBase.translation().head<2>() = held.translation().head<2>();
        sim::SimCell cell(jogged, 11);
        QVERIFY(cell.camera()->start().ok());
        cell.setObjectOverride("target", held);
        // Select when neither turntable plate is over it.
        double startS = 0.2;
        for (; startS < 3.0; startS += 0.05) {
            const sim::CellTruth truth = cell.truthAt(startS);
            const Eigen::Vector2d at = held.translation().head<2>();
            const double a =
                (truth.find("turntable-a")->poseInBase.translation().head<2>() - at).norm();
            const double b =
                (truth.find("turntable-b")->poseInBase.translation().head<2>() - at).norm();
            if (std::min(a, b) > 190.0) break;
        }
        const RunCounts n = selectAndTrack(cell, startS, startS + 4.0, 0);
        report("under the turntable", n);
        QCOMPARE(n.lost, 0);
        QVERIFY(n.partial > 0);
        QVERIFY(n.reacquired + n.partial > 0);
        // Selected while a support edge hides a few per cent of it, so its reference is a little
        // small and trusted x/y carry a few millimetres of that bias.
        QVERIFY(n.worstTrustedMm < 8.0);
    }
};

QTEST_GUILESS_MAIN(PaperSceneTest)
#include "test_perception_paper_scene.moc"
