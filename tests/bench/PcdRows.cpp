#include "tests/bench/PcdRows.h"

#include "core/recording/PcdFile.h"

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

namespace vgr::bench {

namespace {

bool sameCloud(const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() &&
           std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

}  // namespace

void addPcdReadRows(const BenchFrames& frames, int repetitions, StageRows& out) {
    namespace fs = std::filesystem;
    const cv::Mat& cloud = frames.frames[1].frame->cloud;
    const fs::path dir = fs::temp_directory_path() / ("vgr-bench-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string ours = (dir / "ours.pcd").string();
    const std::string compressed = (dir / "pcl-compressed.pcd").string();
    if (!writeOrganizedPcd(ours, cloud)) {
        out.sameResults = false;
        out.differences.push_back("PCD rows: cannot write " + ours);
        return;
    }
    {
        pcl::PointCloud<pcl::PointXYZ> pc(static_cast<std::uint32_t>(cloud.cols),
                                          static_cast<std::uint32_t>(cloud.rows));
        for (int r = 0; r < cloud.rows; ++r)
            for (int c = 0; c < cloud.cols; ++c) {
                const cv::Vec3f p = cloud.at<cv::Vec3f>(r, c);
                pc(c, r) = pcl::PointXYZ(p[0], p[1], p[2]);
            }
        pcl::io::savePCDFileBinaryCompressed(compressed, pc);
    }
    for (const auto& [path, format] : {std::pair{ours, std::string("binary")},
                                       std::pair{compressed, std::string("binary_compressed")}}) {
        StageRow ourRow{"PCD read (ours), " + format, "readOrganizedPcd into CV_32FC3", {}};
        StageRow pclRow{"PCD read (pcl::io), " + format,
                        "pcl::io::loadPCDFile into PointXYZ, then into CV_32FC3",
                        {}};
        cv::Mat a, b(cloud.size(), CV_32FC3);
        pcl::PointCloud<pcl::PointXYZ> pc;
        for (int k = 0; k < repetitions; ++k) {
            ourRow.ms.add(timeMs([&] { a = readOrganizedPcd(path).value(); }));
            pclRow.ms.add(timeMs([&] {
                pcl::io::loadPCDFile(path, pc);
                for (int r = 0; r < b.rows; ++r) {
                    auto* row = b.ptr<cv::Vec3f>(r);
                    for (int c = 0; c < b.cols; ++c) {
                        const auto& p = pc(c, r);
                        row[c] = cv::Vec3f(p.x, p.y, p.z);
                    }
                }
            }));
        }
        if (!sameCloud(a, cloud) || !sameCloud(b, cloud)) {
            out.sameResults = false;
            out.differences.push_back("PCD read, " + format + ": a reader returned another cloud");
        }
        out.rows.push_back(std::move(ourRow));
        out.rows.push_back(std::move(pclRow));
    }
    fs::remove_all(dir);
}

}  // namespace vgr::bench
