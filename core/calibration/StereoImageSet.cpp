#include "core/calibration/StereoImageSet.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>

namespace vgr::calib {

namespace fs = std::filesystem;

namespace {

bool isImage(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    static const std::vector<std::string> known{".png", ".jpg",  ".jpeg", ".bmp",
                                                ".tif", ".tiff", ".pgm",  ".ppm"};
    return std::find(known.begin(), known.end(), ext) != known.end();
}

std::vector<fs::path> imagesIn(const fs::path& dir) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.is_regular_file() && isImage(entry.path())) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

ImagePairList pairSubFolders(const fs::path& leftDir, const fs::path& rightDir) {
    ImagePairList out;
    std::map<std::string, fs::path> rights;
    for (const auto& p : imagesIn(rightDir)) rights[p.filename().string()] = p;
    for (const auto& p : imagesIn(leftDir)) {
        const std::string name = p.filename().string();
        const auto it = rights.find(name);
        if (it == rights.end()) {
            out.unpaired.push_back({"left/" + name, "no right/" + name});
            continue;
        }
        out.pairs.push_back({name, p.string(), it->second.string()});
        rights.erase(it);
    }
    for (const auto& [name, path] : rights)
        out.unpaired.push_back({"right/" + name, "no left/" + name});
    return out;
}

ImagePairList pairByPrefix(const fs::path& dir) {
    // left-0001.png, left01.jpg, left_7.bmp: side, separator, number, extension.
    static const std::regex pattern(R"(^(left|right)[-_]?(\d+)(\.[A-Za-z]+)$)", std::regex::icase);
    std::map<std::pair<long, std::string>, fs::path> lefts, rights;
    for (const auto& p : imagesIn(dir)) {
        std::smatch m;
        const std::string name = p.filename().string();
        if (!std::regex_match(name, m, pattern)) continue;
        std::string side = m[1].str();
        std::transform(side.begin(), side.end(), side.begin(),
                       [](unsigned char c) { return std::tolower(c); });
        (side == "left" ? lefts : rights)[{std::stol(m[2].str()), m[3].str()}] = p;
    }
    ImagePairList out;
    for (const auto& [key, path] : lefts) {
        const auto it = rights.find(key);
        if (it == rights.end()) {
            out.unpaired.push_back({path.filename().string(),
                                    "no right image with number " + std::to_string(key.first)});
            continue;
        }
        out.pairs.push_back({path.filename().string(), path.string(), it->second.string()});
        rights.erase(it);
    }
    for (const auto& [key, path] : rights)
        out.unpaired.push_back(
            {path.filename().string(), "no left image with number " + std::to_string(key.first)});
    return out;
}

}  // namespace

Result<ImagePairList> findImagePairs(const std::string& directory) {
    using R = Result<ImagePairList>;
    std::error_code error;
    const fs::path dir(directory);
    if (!fs::is_directory(dir, error)) return R::failure(directory + ": not a folder");
    try {
        ImagePairList list = fs::is_directory(dir / "left") && fs::is_directory(dir / "right")
                                 ? pairSubFolders(dir / "left", dir / "right")
                                 : pairByPrefix(dir);
        if (list.pairs.empty())
            return R::failure(directory +
                              ": no image pairs (expected left-NNNN.png and right-NNNN.png, "
                              "leftNN.jpg and rightNN.jpg, or sub-folders left/ and right/ with "
                              "the same file names)");
        return list;
    } catch (const fs::filesystem_error& e) {
        return R::failure(directory + ": " + e.what());
    }
}

std::vector<StereoSample> detectBoardInPairs(
    const std::vector<ImagePair>& pairs, const BoardDetector& detector,
    const std::function<void(double, const std::string&)>& progress) {
    std::vector<StereoSample> samples;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        if (progress)
            progress(static_cast<double>(i) / pairs.size(),
                     "detecting the board in " + pairs[i].name);
        StereoSample s;
        s.name = pairs[i].name;
        const cv::Mat left = cv::imread(pairs[i].leftPath, cv::IMREAD_GRAYSCALE);
        const cv::Mat right = cv::imread(pairs[i].rightPath, cv::IMREAD_GRAYSCALE);
        s.leftSize = left.size();
        s.rightSize = right.size();
        s.left = left.empty() ? BoardDetection{{}, {}, "cannot read " + pairs[i].leftPath}
                              : detector.detect(left);
        s.right = right.empty() ? BoardDetection{{}, {}, "cannot read " + pairs[i].rightPath}
                                : detector.detect(right);
        samples.push_back(std::move(s));
    }
    if (progress) progress(1.0, "board detection done");
    return samples;
}

}  // namespace vgr::calib
