#include "core/recording/PcdHeader.h"

#include <cstdint>
#include <cstring>
#include <sstream>

namespace vgr {

namespace {

bool knownType(char type, int size) {
    if (type == 'F') return size == 4 || size == 8;
    if (type == 'I' || type == 'U') return size == 1 || size == 2 || size == 4 || size == 8;
    return false;
}

template <typename T>
float load(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return static_cast<float>(v);
}

}  // namespace

float pcdValueAsFloat(const PcdField& field, const unsigned char* p) {
    switch (field.type) {
        case 'F':
            return field.size == 4 ? load<float>(p) : load<double>(p);
        case 'I':
            switch (field.size) {
                case 1:
                    return load<std::int8_t>(p);
                case 2:
                    return load<std::int16_t>(p);
                case 4:
                    return load<std::int32_t>(p);
                default:
                    return load<std::int64_t>(p);
            }
        default:
            switch (field.size) {
                case 1:
                    return load<std::uint8_t>(p);
                case 2:
                    return load<std::uint16_t>(p);
                case 4:
                    return load<std::uint32_t>(p);
                default:
                    return load<std::uint64_t>(p);
            }
    }
}

Result<PcdHeader> readPcdHeader(std::istream& in, const std::string& path) {
    using R = Result<PcdHeader>;
    PcdHeader h;
    std::vector<int> sizes, counts;
    std::vector<char> types;
    bool haveData = false;
    std::string line;
    int lineNo = 0;
    while (!haveData && std::getline(in, line)) {
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        std::string key;
        ls >> key;
        const std::string where = path + ": line " + std::to_string(lineNo) + " (" + key + "): ";
        if (key == "FIELDS") {
            for (std::string f; ls >> f;) h.fields.push_back(PcdField{f});
        } else if (key == "SIZE") {
            for (int s; ls >> s;) sizes.push_back(s);
        } else if (key == "TYPE") {
            for (char t; ls >> t;) types.push_back(t);
        } else if (key == "COUNT") {
            for (int c; ls >> c;) counts.push_back(c);
        } else if (key == "WIDTH") {
            if (!(ls >> h.width)) return R::failure(where + "not a number");
        } else if (key == "HEIGHT") {
            if (!(ls >> h.height)) return R::failure(where + "not a number");
        } else if (key == "POINTS") {
            if (!(ls >> h.points)) return R::failure(where + "not a number");
        } else if (key == "DATA") {
            ls >> h.data;
            haveData = true;
        }
    }
    if (!haveData)
        return R::failure(path + ": no DATA line in the PCD header (read " +
                          std::to_string(lineNo) + " lines)");
    const std::size_t n = h.fields.size();
    if (n == 0) return R::failure(path + ": the PCD header has no FIELDS");
    if (sizes.size() != n || types.size() != n || (!counts.empty() && counts.size() != n))
        return R::failure(path + ": FIELDS names " + std::to_string(n) + " fields but SIZE has " +
                          std::to_string(sizes.size()) + ", TYPE " + std::to_string(types.size()) +
                          " and COUNT " + std::to_string(counts.size()) + " entries");
    // Bounds that no camera reaches, so that sizes computed from them cannot overflow.
    constexpr int kMaxSide = 1 << 16;
    constexpr std::size_t kMaxPointBytes = 1 << 16;
    std::size_t offset = 0;
    int token = 0;
    for (std::size_t i = 0; i < n; ++i) {
        PcdField& f = h.fields[i];
        f.size = sizes[i];
        f.type = types[i];
        f.count = counts.empty() ? 1 : counts[i];
        if (!knownType(f.type, f.size) || f.count < 1)
            return R::failure(path + ": field '" + f.name + "' has TYPE " + f.type + ", SIZE " +
                              std::to_string(f.size) + ", COUNT " + std::to_string(f.count) +
                              ", which PCD does not define");
        if (static_cast<std::size_t>(f.count) > kMaxPointBytes ||
            offset + static_cast<std::size_t>(f.size) * static_cast<std::size_t>(f.count) >
                kMaxPointBytes)
            return R::failure(path + ": field '" + f.name + "' makes a point longer than " +
                              std::to_string(kMaxPointBytes) + " bytes (COUNT " +
                              std::to_string(f.count) + ")");
        f.offset = offset;
        for (int k = 0; k < 3; ++k)
            if (h.xyz[k] < 0 && f.name == std::string(1, static_cast<char>('x' + k))) {
                h.xyz[k] = static_cast<int>(i);
                h.xyzToken[k] = token;
            }
        offset += static_cast<std::size_t>(f.size) * static_cast<std::size_t>(f.count);
        token += f.count;
    }
    h.pointBytes = offset;
    h.valuesPerPoint = token;
    if (h.xyz[0] < 0 || h.xyz[1] < 0 || h.xyz[2] < 0)
        return R::failure(path + ": the PCD file has no fields x, y and z");
    if (h.width <= 0 || h.height <= 1)
        return R::failure(path + ": not an organized cloud (WIDTH " + std::to_string(h.width) +
                          ", HEIGHT " + std::to_string(h.height) + ")");
    if (h.width > kMaxSide || h.height > kMaxSide)
        return R::failure(path + ": WIDTH " + std::to_string(h.width) + " x HEIGHT " +
                          std::to_string(h.height) + " is larger than " + std::to_string(kMaxSide) +
                          " on a side");
    const long long expected = static_cast<long long>(h.width) * h.height;
    if (h.points < 0) h.points = expected;
    if (h.points != expected)
        return R::failure(path + ": POINTS " + std::to_string(h.points) +
                          " is not WIDTH x HEIGHT (" + std::to_string(expected) + ")");
    return h;
}

}  // namespace vgr
