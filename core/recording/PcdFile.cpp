#include "core/recording/PcdFile.h"

#include "core/recording/PcdHeader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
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

using CloudResult = Result<cv::Mat>;

// Bytes left in `in` from where it stands. A header may claim any size: the reader allocates
// only what the file can actually hold, so a corrupt header is an error, never a huge allocation.
std::size_t bytesLeft(std::istream& in) {
    const std::streampos here = in.tellg();
    if (here < 0) return 0;
    in.seekg(0, std::ios::end);
    const std::streampos end = in.tellg();
    in.seekg(here);
    return end > here ? static_cast<std::size_t>(end - here) : 0;
}

// LZF (liblzf's format, which PCL's binary_compressed uses). Returns the bytes written, or -1
// when the input is corrupt or does not fit `out`.
long long lzfDecompress(const unsigned char* in, std::size_t inSize, unsigned char* out,
                        std::size_t outSize) {
    const unsigned char* ip = in;
    const unsigned char* const inEnd = in + inSize;
    unsigned char* op = out;
    unsigned char* const outEnd = out + outSize;
    while (ip < inEnd) {
        std::size_t ctrl = *ip++;
        if (ctrl < 32) {  // a literal run of ctrl + 1 bytes
            const std::size_t len = ctrl + 1;
            if (static_cast<std::size_t>(outEnd - op) < len ||
                static_cast<std::size_t>(inEnd - ip) < len)
                return -1;
            std::memcpy(op, ip, len);
            op += len;
            ip += len;
        } else {  // a back reference: length, then distance
            std::size_t len = ctrl >> 5;
            std::size_t back = (ctrl & 0x1f) << 8;
            if (len == 7) {
                if (ip >= inEnd) return -1;
                len += *ip++;
            }
            if (ip >= inEnd) return -1;
            back += *ip++;
            len += 2;
            if (static_cast<std::size_t>(op - out) < back + 1 ||
                static_cast<std::size_t>(outEnd - op) < len)
                return -1;
            const unsigned char* ref = op - back - 1;
            for (std::size_t k = 0; k < len; ++k) *op++ = *ref++;  // may overlap: byte by byte
        }
    }
    return op - out;
}

// x, y, z of every point from binary data: `pointStride` bytes from one point to the next, and
// `fieldBlock[k]` the start of field xyz[k]'s bytes for point 0 (row-major "binary" data has
// them inside one point; field-major "binary_compressed" data has one block per field).
void extractXyz(const PcdHeader& h, const unsigned char* const fieldStart[3],
                const std::size_t stride[3], cv::Mat& cloud) {
    const PcdField* f[3] = {&h.fields[static_cast<std::size_t>(h.xyz[0])],
                            &h.fields[static_cast<std::size_t>(h.xyz[1])],
                            &h.fields[static_cast<std::size_t>(h.xyz[2])]};
    std::size_t i = 0;
    for (int r = 0; r < h.height; ++r) {
        float* row = cloud.ptr<float>(r);
        for (int c = 0; c < h.width; ++c, ++i)
            for (int k = 0; k < 3; ++k)
                row[3 * c + k] = pcdValueAsFloat(*f[k], fieldStart[k] + i * stride[k]);
    }
}

CloudResult readBinary(std::istream& in, const PcdHeader& h, const std::string& path) {
    const std::size_t points = static_cast<std::size_t>(h.points);
    if (bytesLeft(in) < points * h.pointBytes)
        return CloudResult::failure(
            path + ": truncated: the header promises " + std::to_string(points * h.pointBytes) +
            " bytes of points, the file holds " + std::to_string(bytesLeft(in)));
    std::vector<unsigned char> data(points * h.pointBytes);
    in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size()));
    if (static_cast<std::size_t>(in.gcount()) != data.size())
        return CloudResult::failure(path + ": truncated at point " +
                                    std::to_string(static_cast<std::size_t>(in.gcount()) /
                                                   std::max<std::size_t>(h.pointBytes, 1)) +
                                    " of " + std::to_string(points));
    cv::Mat cloud(h.height, h.width, CV_32FC3);
    const PcdField& x = h.fields[static_cast<std::size_t>(h.xyz[0])];
    if (h.pointBytes == 12 && x.offset == 0 && x.type == 'F' && x.size == 4 && h.xyz[1] == 1 &&
        h.xyz[2] == 2 && h.fields.size() == 3) {
        std::memcpy(cloud.data, data.data(), data.size());  // our own layout: x y z floats
        return cloud;
    }
    const unsigned char* start[3];
    std::size_t stride[3];
    for (int k = 0; k < 3; ++k) {
        start[k] = data.data() + h.fields[static_cast<std::size_t>(h.xyz[k])].offset;
        stride[k] = h.pointBytes;
    }
    extractXyz(h, start, stride, cloud);
    return cloud;
}

CloudResult readCompressed(std::istream& in, const PcdHeader& h, const std::string& path) {
    std::uint32_t sizes[2] = {0, 0};  // compressed, uncompressed
    if (!in.read(reinterpret_cast<char*>(sizes), sizeof sizes))
        return CloudResult::failure(path + ": truncated before the compressed data's sizes");
    const std::size_t points = static_cast<std::size_t>(h.points);
    if (sizes[1] != points * h.pointBytes)
        return CloudResult::failure(path + ": the compressed data holds " +
                                    std::to_string(sizes[1]) + " bytes, the header says " +
                                    std::to_string(points * h.pointBytes));
    // LZF expands at most 264 bytes from 3 (a longest back reference), so more than 100 times
    // the compressed size is corruption, as is a compressed block longer than the file.
    if (sizes[0] > bytesLeft(in))
        return CloudResult::failure(path + ": truncated in the compressed data (" +
                                    std::to_string(bytesLeft(in)) + " of " +
                                    std::to_string(sizes[0]) + " bytes)");
    if (static_cast<std::uint64_t>(sizes[1]) > 100ull * sizes[0] + 64)
        return CloudResult::failure(path + ": the compressed data is corrupt (" +
                                    std::to_string(sizes[0]) + " bytes cannot hold " +
                                    std::to_string(sizes[1]) + ")");
    std::vector<unsigned char> packed(sizes[0]), data(sizes[1]);
    in.read(reinterpret_cast<char*>(packed.data()), static_cast<std::streamsize>(packed.size()));
    if (static_cast<std::size_t>(in.gcount()) != packed.size())
        return CloudResult::failure(path + ": truncated in the compressed data (" +
                                    std::to_string(in.gcount()) + " of " +
                                    std::to_string(sizes[0]) + " bytes)");
    if (lzfDecompress(packed.data(), packed.size(), data.data(), data.size()) !=
        static_cast<long long>(data.size()))
        return CloudResult::failure(path + ": the compressed data is corrupt");
    // Field-major: each field's values for all points, one field after the other.
    const unsigned char* start[3];
    std::size_t stride[3];
    for (int k = 0; k < 3; ++k) {
        std::size_t block = 0;
        for (int f = 0; f < h.xyz[k]; ++f)
            block += static_cast<std::size_t>(h.fields[static_cast<std::size_t>(f)].size) *
                     static_cast<std::size_t>(h.fields[static_cast<std::size_t>(f)].count);
        const PcdField& field = h.fields[static_cast<std::size_t>(h.xyz[k])];
        stride[k] = static_cast<std::size_t>(field.size) * static_cast<std::size_t>(field.count);
        start[k] = data.data() + block * points;
    }
    cv::Mat cloud(h.height, h.width, CV_32FC3);
    extractXyz(h, start, stride, cloud);
    return cloud;
}

CloudResult readAscii(std::istream& in, const PcdHeader& h, const std::string& path) {
    // Each value takes at least one character and a separator.
    const std::size_t values =
        static_cast<std::size_t>(h.points) * static_cast<std::size_t>(h.valuesPerPoint);
    if (bytesLeft(in) + 1 < 2 * values)
        return CloudResult::failure(path + ": truncated: the header promises " +
                                    std::to_string(values) + " values, the file is too short");
    cv::Mat cloud(h.height, h.width, CV_32FC3);
    std::string tok;
    for (int r = 0; r < h.height; ++r) {
        float* row = cloud.ptr<float>(r);
        for (int c = 0; c < h.width; ++c) {
            for (int t = 0; t < h.valuesPerPoint; ++t) {
                if (!(in >> tok))
                    return CloudResult::failure(path + ": truncated at point " +
                                                std::to_string(r * h.width + c));
                for (int k = 0; k < 3; ++k) {
                    if (t != h.xyzToken[k]) continue;
                    char* end = nullptr;
                    row[3 * c + k] = std::strtof(tok.c_str(), &end);
                    if (end == tok.c_str())
                        return CloudResult::failure(path + ": '" + tok +
                                                    "' is not a number at point " +
                                                    std::to_string(r * h.width + c));
                }
            }
        }
    }
    return cloud;
}

}  // namespace

Result<cv::Mat> readOrganizedPcd(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return CloudResult::failure(path + ": cannot open");
    return readOrganizedPcd(in, path);
}

namespace {

// An infinity (written as such, or a double too large for a float) becomes NaN, PCL's "no
// measurement", which the preprocessor drops: no infinity reaches the tracker. NaN stays NaN,
// so our own files still round-trip exactly.
void markInfinitiesUnmeasured(cv::Mat& cloud) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int r = 0; r < cloud.rows; ++r) {
        float* p = cloud.ptr<float>(r);
        for (int k = 0; k < 3 * cloud.cols; ++k)
            if (std::isinf(p[k])) p[k] = nan;
    }
}

CloudResult readPoints(std::istream& in, const PcdHeader& h, const std::string& path) {
    if (h.data == "binary") return readBinary(in, h, path);
    if (h.data == "binary_compressed") return readCompressed(in, h, path);
    if (h.data == "ascii") return readAscii(in, h, path);
    return CloudResult::failure(path + ": DATA " + h.data +
                                " is not a PCD data format (ascii, binary, binary_compressed)");
}

}  // namespace

Result<cv::Mat> readOrganizedPcd(std::istream& in, const std::string& path) {
    auto header = readPcdHeader(in, path);
    if (!header) return CloudResult::failure(header.error());
    auto cloud = readPoints(in, header.value(), path);
    if (cloud) markInfinitiesUnmeasured(cloud.value());
    return cloud;
}

}  // namespace vgr
