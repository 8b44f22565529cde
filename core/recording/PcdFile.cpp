#include "core/recording/PcdFile.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace vgr {

Status writeOrganizedPcd(const std::string& path, const cv::Mat& cloud) {
    if (cloud.empty() || cloud.type() != CV_32FC3)
        return Status::failure(path + ": cloud must be a non-empty CV_32FC3 image");
    const std::string tmp = path + ".part";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) return Status::failure(path + ": cannot open for writing");
        out << "# .PCD v0.7 - Point Cloud Data file format\n"
            << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
            << "WIDTH " << cloud.cols << "\nHEIGHT " << cloud.rows << "\n"
            << "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << cloud.total() << "\nDATA binary\n";
        for (int r = 0; r < cloud.rows; ++r)
            out.write(reinterpret_cast<const char*>(cloud.ptr<float>(r)),
                      static_cast<std::streamsize>(cloud.cols * 3 * sizeof(float)));
        if (!out) return Status::failure(path + ": write failed (disk full?)");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
        return Status::failure(path + ": cannot rename the finished file into place");
    return Status::success();
}

namespace {

struct PcdHeader {
    std::vector<std::string> fields;
    std::vector<int> sizes;
    std::vector<char> types;
    int width = 0;
    int height = 0;
    std::string data;
};

Result<PcdHeader> readHeader(std::istream& in, const std::string& path) {
    PcdHeader h;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        std::string key;
        ls >> key;
        if (key == "FIELDS") {
            for (std::string f; ls >> f;) h.fields.push_back(f);
        } else if (key == "SIZE") {
            for (int s; ls >> s;) h.sizes.push_back(s);
        } else if (key == "TYPE") {
            for (char t; ls >> t;) h.types.push_back(t);
        } else if (key == "WIDTH") {
            ls >> h.width;
        } else if (key == "HEIGHT") {
            ls >> h.height;
        } else if (key == "DATA") {
            ls >> h.data;
            return h;
        }
    }
    return Result<PcdHeader>::failure(path + ": no DATA line in the PCD header (read " +
                                      std::to_string(lineNo) + " lines)");
}

}  // namespace

Result<cv::Mat> readOrganizedPcd(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Result<cv::Mat>::failure(path + ": cannot open");
    auto header = readHeader(in, path);
    if (!header) return Result<cv::Mat>::failure(header.error());
    const PcdHeader& h = header.value();
    const bool xyzFloat = h.fields.size() >= 3 && h.fields[0] == "x" && h.fields[1] == "y" &&
                          h.fields[2] == "z" && h.sizes.size() == h.fields.size() &&
                          h.types.size() == h.fields.size() && h.sizes[0] == 4 && h.sizes[1] == 4 &&
                          h.sizes[2] == 4 && h.types[0] == 'F';
    if (!xyzFloat) return Result<cv::Mat>::failure(path + ": expected float fields 'x y z' first");
    if (h.width <= 0 || h.height <= 1)
        return Result<cv::Mat>::failure(path + ": not an organized cloud (WIDTH " +
                                        std::to_string(h.width) + ", HEIGHT " +
                                        std::to_string(h.height) + ")");
    int pointBytes = 0;
    for (int s : h.sizes) pointBytes += s;
    cv::Mat cloud(h.height, h.width, CV_32FC3);
    if (h.data == "binary") {
        std::vector<char> point(static_cast<size_t>(pointBytes));
        for (int r = 0; r < h.height; ++r) {
            float* row = cloud.ptr<float>(r);
            for (int c = 0; c < h.width; ++c) {
                if (!in.read(point.data(), pointBytes))
                    return Result<cv::Mat>::failure(path + ": truncated at point " +
                                                    std::to_string(r * h.width + c));
                std::memcpy(row + 3 * c, point.data(), 3 * sizeof(float));
            }
        }
    } else if (h.data == "ascii") {
        const size_t extra = h.fields.size() - 3;
        for (int r = 0; r < h.height; ++r) {
            float* row = cloud.ptr<float>(r);
            for (int c = 0; c < h.width; ++c) {
                std::string tok[3];
                if (!(in >> tok[0] >> tok[1] >> tok[2]))
                    return Result<cv::Mat>::failure(path + ": truncated at point " +
                                                    std::to_string(r * h.width + c));
                for (int k = 0; k < 3; ++k) {
                    char* end = nullptr;
                    row[3 * c + k] = std::strtof(tok[k].c_str(), &end);
                    if (end == tok[k].c_str())
                        return Result<cv::Mat>::failure(path + ": '" + tok[k] +
                                                        "' is not a number at point " +
                                                        std::to_string(r * h.width + c));
                }
                for (size_t k = 0; k < extra; ++k) in >> tok[0];
            }
        }
    } else {
        return Result<cv::Mat>::failure(path + ": DATA " + h.data +
                                        " is not supported (binary or ascii)");
    }
    return cloud;
}

}  // namespace vgr
