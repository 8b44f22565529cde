#include "core/runtime/Mailbox.h"
#include "core/runtime/PoseHistory.h"
#include "core/runtime/RunStatistics.h"

#include <QtTest>

#include <thread>

using namespace vgr;

class TestRuntimePieces : public QObject {
    Q_OBJECT
  private slots:
    void mailboxKeepsOnlyTheNewest() {
        Mailbox<int> box;
        QVERIFY(box.latest() == nullptr);
        box.publish(std::make_shared<const int>(1));
        box.publish(std::make_shared<const int>(2));
        auto [v, version] = box.latestWithVersion();
        QCOMPARE(*v, 2);
        QCOMPARE(version, std::uint64_t(2));
    }
    // A mailbox that keeps 3: a consumer 2 behind takes each in turn; one 4 behind takes the
    // oldest kept and sees the gap; latest() is the newest all along.
    void mailboxKeepingSeveralHandsThemOverInTurn() {
        Mailbox<int> box(3);
        for (int i = 1; i <= 5; ++i) box.publish(std::make_shared<const int>(10 * i));
        QCOMPARE(*box.latest(), 50);
        auto next = box.waitNext(3, std::chrono::milliseconds(0));
        QCOMPARE(*next.value, 40);
        QCOMPARE(next.version, std::uint64_t(4));
        next = box.waitNext(4, std::chrono::milliseconds(0));
        QCOMPARE(next.version, std::uint64_t(5));
        next = box.waitNext(1, std::chrono::milliseconds(0));  // 2 fell out: 3 is the oldest kept
        QCOMPARE(*next.value, 30);
        QCOMPARE(next.version, std::uint64_t(3));
        next = box.waitNext(5, std::chrono::milliseconds(1));  // nothing newer: the newest
        QCOMPARE(next.version, std::uint64_t(5));
        // A mailbox that keeps one hands over the newest, as waitNewer does.
        Mailbox<int> one;
        for (int i = 1; i <= 3; ++i) one.publish(std::make_shared<const int>(i));
        QCOMPARE(one.waitNext(0, std::chrono::milliseconds(0)).version, std::uint64_t(3));
        // reset() lets go of every kept value and keeps the count.
        box.reset();
        QVERIFY(box.latest() == nullptr);
        QVERIFY(!box.waitNext(3, std::chrono::milliseconds(0)).value);
        QCOMPARE(box.latestWithVersion().second, std::uint64_t(5));
    }
    void mailboxWaitWakesOnPublish() {
        Mailbox<int> box;
        std::thread producer([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            box.publish(std::make_shared<const int>(42));
        });
        auto [v, version] = box.waitNewer(0, std::chrono::milliseconds(2000));
        producer.join();
        QVERIFY(v);
        QCOMPARE(*v, 42);
        QCOMPARE(version, std::uint64_t(1));
    }
    void mailboxWaitTimesOut() {
        Mailbox<int> box;
        box.publish(std::make_shared<const int>(1));
        const auto t0 = std::chrono::steady_clock::now();
        auto [v, version] = box.waitNewer(1, std::chrono::milliseconds(30));
        QVERIFY(std::chrono::steady_clock::now() - t0 >= std::chrono::milliseconds(25));
        QCOMPARE(version, std::uint64_t(1));  // nothing newer
    }
    void poseHistoryInterpolates() {
        PoseHistory h(8);
        QVERIFY(!h.at(0.0));
        h.push(0.0, poseFromXyzRpy(0, 0, 0, 0, 0, 0));
        h.push(1.0, poseFromXyzRpy(100, 0, 0, 0, 0, 0.5));
        const auto mid = h.at(0.25);
        QVERIFY(mid);
        QVERIFY(std::abs(mid->translation().x() - 25.0) < 1e-9);
        QVERIFY(std::abs(rpyFromRotation(mid->linear())[2] - 0.125) < 1e-9);
        QVERIFY(std::abs(h.at(5.0)->translation().x() - 100.0) < 1e-12);  // newest
        QVERIFY(!h.at(-1.0));                                             // older than the history
    }
    void poseHistoryForgetsTheOldest() {
        PoseHistory h(4);
        for (int i = 0; i < 10; ++i) h.push(i, poseFromXyzRpy(i, 0, 0, 0, 0, 0));
        QVERIFY(!h.at(5.5));  // only 6..9 remain
        QVERIFY(std::abs(h.at(6.5)->translation().x() - 6.5) < 1e-9);
        h.push(3.0, Pose::Identity());  // backwards in time: ignored
        QVERIFY(std::abs(h.at(9.0)->translation().x() - 9.0) < 1e-12);
    }
    void statistics() {
        const ErrorSummary s = summarizeMagnitudes({3.0, -4.0, std::nan(""), 0.0});
        QCOMPARE(s.count, std::size_t(3));
        QVERIFY(std::abs(s.rms - std::sqrt(25.0 / 3.0)) < 1e-12);
        QCOMPARE(s.max, 4.0);
        std::vector<double> v;
        for (int i = 1; i <= 100; ++i) v.push_back(i);
        QCOMPARE(percentile(v, 0.5), 50.0);
        QCOMPARE(percentile(v, 0.95), 95.0);
        QCOMPARE(percentile(v, 0.99), 99.0);
        QCOMPARE(percentile({}, 0.5), 0.0);
    }
};

QTEST_GUILESS_MAIN(TestRuntimePieces)
#include "test_core_runtime_pieces.moc"
