// Our PCD reader and writer against PCL's: PCL reads what we write, and we read every field
// layout PCL writes (point types with more fields than x y z, fields in another order, 8-byte
// and integer types, COUNT > 1) in each of its three data formats: the x, y, z written, and the
// same that PCL's reader returns where it can convert them.

#include "core/recording/PcdFile.h"

#include <QtTest>

#include "TestCloud.h"
#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

using namespace vgr;

namespace {

using vgr::test::makeCloud;

enum class Format { Ascii, Binary, BinaryCompressed };
const char* name(Format f) {
    return f == Format::Ascii ? "ascii" : f == Format::Binary ? "binary" : "binary_compressed";
}

int write(const std::string& path, const pcl::PCLPointCloud2& cloud, Format f) {
    pcl::PCDWriter writer;
    if (f == Format::Ascii) return writer.writeASCII(path, cloud);
    if (f == Format::Binary) return writer.writeBinary(path, cloud);
    return writer.writeBinaryCompressed(path, cloud);
}

// x, y, z on a grid, with one NaN point (float types) and integral values elsewhere, so that
// every type holds them exactly.
template <typename PointT>
pcl::PointCloud<PointT> gridCloud(int w, int h) {
    pcl::PointCloud<PointT> pc(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h));
    for (int i = 0; i < w * h; ++i) {
        PointT p;
        p.x = static_cast<float>(i % w) - 3.0f;
        p.y = -static_cast<float>(i / w);
        p.z = 500.0f + static_cast<float>(i);
        pc[static_cast<std::size_t>(i)] = p;
    }
    pc[3].x = pc[3].y = pc[3].z = std::nanf("");
    pc.is_dense = false;
    return pc;
}

// A layout no point type has: other fields first, x y z as double and int, a COUNT of 3.
pcl::PCLPointCloud2 customLayout(int w, int h) {
    pcl::PCLPointCloud2 c;
    c.width = static_cast<std::uint32_t>(w);
    c.height = static_cast<std::uint32_t>(h);
    const auto field = [&](const char* n, std::uint32_t offset, std::uint8_t type,
                           std::uint32_t count) {
        pcl::PCLPointField f;
        f.name = n;
        f.offset = offset;
        f.datatype = type;
        f.count = count;
        c.fields.push_back(f);
    };
    field("label", 0, pcl::PCLPointField::UINT16, 1);
    field("hist", 2, pcl::PCLPointField::FLOAT32, 3);
    field("z", 14, pcl::PCLPointField::FLOAT64, 1);
    field("y", 22, pcl::PCLPointField::INT32, 1);
    field("x", 26, pcl::PCLPointField::FLOAT64, 1);
    c.point_step = 34;
    c.row_step = c.point_step * c.width;
    c.data.resize(static_cast<std::size_t>(c.row_step) * c.height);
    for (int i = 0; i < w * h; ++i) {
        unsigned char* p = c.data.data() + static_cast<std::size_t>(i) * c.point_step;
        const std::uint16_t label = static_cast<std::uint16_t>(i);
        const float hist[3] = {1.0f, 2.0f, float(i)};
        const double z = 700.0 + i, x = 2.0 * i - 5.0;
        const std::int32_t y = -3 * i;
        std::memcpy(p, &label, 2);
        std::memcpy(p + 2, hist, 12);
        std::memcpy(p + 14, &z, 8);
        std::memcpy(p + 22, &y, 4);
        std::memcpy(p + 26, &x, 8);
    }
    return c;
}

bool sameValue(float a, float b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

}  // namespace

class TestCorePcdInterop : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

  private slots:
    void pclReadsWhatWeWrite() {
        const cv::Mat cloud = makeCloud(32, 24);
        const std::string path = dir_.filePath("a.pcd").toStdString();
        QVERIFY(writeOrganizedPcd(path, cloud).ok());
        pcl::PointCloud<pcl::PointXYZ> pc;
        QCOMPARE(pcl::io::loadPCDFile(path, pc), 0);
        QCOMPARE(int(pc.width), 32);
        QCOMPARE(int(pc.height), 24);
        for (int r = 0; r < 24; ++r)
            for (int c = 0; c < 32; ++c) {
                const auto& p = pc.at(c, r);
                const cv::Vec3f& q = cloud.at<cv::Vec3f>(r, c);
                QCOMPARE(p.x, q[0]);
                QCOMPARE(p.y, q[1]);
                QCOMPARE(p.z, q[2]);
            }
    }

    void weReadEveryLayoutPclWrites() {
        const int w = 7, h = 5;
        // Point types through PCL's typed writers (what PCL users call), and a layout of our own
        // through its PCLPointCloud2 writer. (PCDWriter::writeBinary of a PCLPointCloud2 made from
        // a type whose fields are not in memory order, such as PointXYZRGBNormal, writes padding
        // with a negative COUNT, which PCL's own reader refuses; ours refuses it too.)
        using Writer = std::function<int(const std::string&, Format)>;
        struct Layout {
            std::string name;
            Writer write;
            bool pclReadsIt;  // PCL's reader converts no double or int x, y, z into PointXYZ
            std::function<cv::Vec3f(int)> expected;
        };
        const auto grid = [w](int i) {
            return i == 3 ? cv::Vec3f(std::nanf(""), std::nanf(""), std::nanf(""))
                          : cv::Vec3f(float(i % w) - 3.0f, -float(i / w), 500.0f + float(i));
        };
        std::vector<Layout> layouts;
        const auto typed = [&](const std::string& n, auto cloud) {
            layouts.push_back({n,
                               [cloud](const std::string& path, Format f) {
                                   if (f == Format::Ascii)
                                       return pcl::io::savePCDFileASCII(path, cloud);
                                   if (f == Format::Binary)
                                       return pcl::io::savePCDFileBinary(path, cloud);
                                   return pcl::io::savePCDFileBinaryCompressed(path, cloud);
                               },
                               true, grid});
        };
        typed("PointXYZ", gridCloud<pcl::PointXYZ>(w, h));
        typed("PointXYZI", gridCloud<pcl::PointXYZI>(w, h));
        typed("PointNormal", gridCloud<pcl::PointNormal>(w, h));
        typed("PointXYZRGBNormal", gridCloud<pcl::PointXYZRGBNormal>(w, h));
        const pcl::PCLPointCloud2 custom = customLayout(w, h);
        layouts.push_back(
            {"custom (double, int, COUNT 3)",
             [custom](const std::string& path, Format f) { return write(path, custom, f); }, false,
             [](int i) {
                 return cv::Vec3f(2.0f * float(i) - 5.0f, -3.0f * float(i), 700.0f + float(i));
             }});
        int files = 0;
        for (const Layout& layout : layouts)
            for (Format f : {Format::Ascii, Format::Binary, Format::BinaryCompressed}) {
                const std::string where = layout.name + ", " + name(f);
                const std::string path =
                    dir_.filePath(QString("layout-%1.pcd").arg(files++)).toStdString();
                QVERIFY2(layout.write(path, f) == 0, where.c_str());
                const auto ours = readOrganizedPcd(path);
                QVERIFY2(ours.ok(), (where + ": " + ours.error()).c_str());
                QCOMPARE(ours->cols, w);
                QCOMPARE(ours->rows, h);
                pcl::PointCloud<pcl::PointXYZ> reference;
                if (layout.pclReadsIt)
                    QVERIFY2(pcl::io::loadPCDFile(path, reference) == 0, where.c_str());
                for (int i = 0; i < w * h; ++i) {
                    const cv::Vec3f q = ours->at<cv::Vec3f>(i / w, i % w);
                    const cv::Vec3f e = layout.expected(i);
                    QVERIFY2(
                        sameValue(q[0], e[0]) && sameValue(q[1], e[1]) && sameValue(q[2], e[2]),
                        (where + ": point " + std::to_string(i)).c_str());
                    if (!layout.pclReadsIt) continue;
                    const auto& p = reference[static_cast<std::size_t>(i)];
                    QVERIFY2(
                        sameValue(q[0], p.x) && sameValue(q[1], p.y) && sameValue(q[2], p.z),
                        (where + ": point " + std::to_string(i) + " differs from PCL's").c_str());
                }
            }
        QCOMPARE(files, 15);
    }

    void corruptCompressedDataIsRefused() {
        const std::string path = dir_.filePath("corrupt.pcd").toStdString();
        pcl::PCLPointCloud2 c;
        pcl::toPCLPointCloud2(gridCloud<pcl::PointXYZ>(40, 30), c);
        QCOMPARE(write(path, c, Format::BinaryCompressed), 0);
        // The first byte of the LZF stream becomes a back reference to before the start.
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        std::string text((std::istreambuf_iterator<char>(f)), {});
        const std::size_t data = text.find("DATA binary_compressed\n");
        QVERIFY(data != std::string::npos);
        f.clear();  // reading to the end set eof
        f.seekp(static_cast<std::streamoff>(data + std::strlen("DATA binary_compressed\n") + 8));
        f.put(char(0xe0));
        f.close();
        const auto r = readOrganizedPcd(path);
        QVERIFY(!r.ok());
        QVERIFY2(r.error().find("corrupt") != std::string::npos, r.error().c_str());
    }

    void unorganizedCloudIsRefused() {
        const std::string path = dir_.filePath("flat.pcd").toStdString();
        pcl::PointCloud<pcl::PointXYZ> flat;
        flat.push_back(pcl::PointXYZ(1, 2, 3));
        flat.push_back(pcl::PointXYZ(1, 2, 3));
        QCOMPARE(pcl::io::savePCDFileBinary(path, flat), 0);
        const auto r = readOrganizedPcd(path);
        QVERIFY(!r.ok());
        QVERIFY2(r.error().find("not an organized") != std::string::npos, r.error().c_str());
    }
};

QTEST_GUILESS_MAIN(TestCorePcdInterop)
#include "test_core_pcd_interop.moc"
