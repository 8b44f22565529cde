#include "core/calibration/StereoCalibrationFile.h"

#include "core/common/AtomicFile.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

namespace vgr::calib {

namespace {

std::string text(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
}

// Values per matrix element of an OpenCV "dt" string ("d", "3f", "2if"), or 0 if it is not one.
int valuesPerElement(const std::string& dt) {
    int total = 0;
    for (std::size_t i = 0; i < dt.size();) {
        int count = 0;
        while (i < dt.size() && std::isdigit(static_cast<unsigned char>(dt[i])) && count < 1000)
            count = 10 * count + (dt[i++] - '0');
        if (i >= dt.size() || std::string("ucwsifdhr").find(dt[i]) == std::string::npos) return 0;
        total += std::max(count, 1);
        ++i;
    }
    return total;
}

const char* boardKindName(BoardKind k) {
    return k == BoardKind::Chessboard ? "chessboard" : "charuco";
}

// More elements than any calibration matrix here has (per-view errors of a thousand views).
constexpr int kMaxMatrixElements = 100000;

class FieldReader {
  public:
    FieldReader(const cv::FileStorage& fs, std::string path) : fs_(fs), path_(std::move(path)) {}

    bool failed() const { return !problem_.empty(); }
    const std::string& problem() const { return problem_; }

    void fail(const std::string& field, const std::string& what) {
        if (problem_.empty()) problem_ = path_ + ": " + field + ": " + what;
    }

    // The field as OpenCV reads it; empty when it is missing (reported) or not a matrix.
    cv::Mat rawMatrix(const std::string& field) {
        cv::Mat m;
        if (failed()) return m;
        const cv::FileNode node = fs_[field];
        if (node.empty()) {
            fail(field, "missing");
            return m;
        }
        // OpenCV allocates rows x cols before it reads the data: check them first, so that a
        // corrupt header is a message, not an allocation of gigabytes.
        if (const std::string problem = opencvMatrixProblem(node, kMaxMatrixElements);
            !problem.empty()) {
            fail(field, problem);
            return m;
        }
        try {
            node >> m;
        } catch (const cv::Exception&) {
            m.release();
        }
        return m;
    }

    cv::Mat matrix(const std::string& field, int rows, int cols) {
        cv::Mat m = rawMatrix(field);
        if (failed()) return cv::Mat();
        if (m.empty()) {
            fail(field, "not an OpenCV matrix (!!opencv-matrix with rows, cols, dt, data)");
            return m;
        }
        if ((rows > 0 && m.rows != rows) || m.cols != cols || m.channels() != 1) {
            fail(field, "is " + std::to_string(m.rows) + "x" + std::to_string(m.cols) +
                            (m.channels() != 1 ? "x" + std::to_string(m.channels()) : "") +
                            ", expected " + (rows > 0 ? std::to_string(rows) : std::string("N")) +
                            "x" + std::to_string(cols));
            return cv::Mat();
        }
        m.convertTo(m, CV_64F);
        if (!cv::checkRange(m)) {
            fail(field, "holds a value that is not a finite number");
            return cv::Mat();
        }
        return m;
    }

    // Distortion: 4, 5, 8, 12 or 14 coefficients, as a row or a column.
    cv::Mat distortion(const std::string& field) {
        cv::Mat m = rawMatrix(field);
        if (failed()) return cv::Mat();
        const int n = static_cast<int>(m.total());
        if (m.empty() || m.channels() != 1 || (m.rows != 1 && m.cols != 1) ||
            !(n == 4 || n == 5 || n == 8 || n == 12 || n == 14)) {
            fail(field, "expected 4, 5, 8, 12 or 14 distortion coefficients");
            return cv::Mat();
        }
        m = m.reshape(1, 1);
        m.convertTo(m, CV_64F);
        if (!cv::checkRange(m)) fail(field, "holds a value that is not a finite number");
        return m;
    }

    double number(const std::string& field, double min, double max) {
        if (failed()) return 0.0;
        const cv::FileNode node = fs_[field];
        if (node.empty() || (!node.isReal() && !node.isInt())) {
            fail(field, node.empty() ? "missing" : "not a number");
            return 0.0;
        }
        const double v = static_cast<double>(node);
        if (!(std::isfinite(v) && v >= min && v <= max))
            fail(field, text(v) + " is out of range [" + text(min) + ", " + text(max) + "]");
        return v;
    }

    void cameraMatrix(const std::string& field, const cv::Mat& k, const cv::Size& size) {
        if (failed()) return;
        const double fx = k.at<double>(0, 0), fy = k.at<double>(1, 1);
        const double cx = k.at<double>(0, 2), cy = k.at<double>(1, 2);
        if (!(fx > 0.0 && fy > 0.0))
            fail(field,
                 "focal lengths must be positive (fx " + text(fx) + ", fy " + text(fy) + ")");
        else if (cx < 0.0 || cx > size.width || cy < 0.0 || cy > size.height)
            fail(field, "principal point (" + text(cx) + ", " + text(cy) + ") lies outside the " +
                            std::to_string(size.width) + "x" + std::to_string(size.height) +
                            " image");
        else if (k.at<double>(1, 0) != 0.0 || k.at<double>(2, 0) != 0.0 ||
                 k.at<double>(2, 1) != 0.0 || k.at<double>(2, 2) != 1.0)
            fail(field, "last row must be 0 0 1 and K(1,0) 0 (an upper-triangular camera matrix)");
    }

    void rotation(const std::string& field, const cv::Mat& r) {
        if (failed()) return;
        const double orthogonality = cv::norm(r * r.t(), cv::Mat::eye(3, 3, CV_64F), cv::NORM_INF);
        if (orthogonality > 1e-6 || cv::determinant(r) < 0.0)
            fail(field, "not a rotation matrix (R*R^T differs from I by " + text(orthogonality) +
                            ", or det < 0)");
    }

  private:
    const cv::FileStorage& fs_;
    std::string path_;
    std::string problem_;
};

}  // namespace

std::string opencvMatrixProblem(const cv::FileNode& node, int maxElements) {
    if (!node.isMap()) return "not an OpenCV matrix (!!opencv-matrix with rows, cols, dt, data)";
    const cv::FileNode rows = node["rows"], cols = node["cols"], dt = node["dt"],
                       data = node["data"];
    if (!rows.isInt() || !cols.isInt() || !dt.isString() || !data.isSeq())
        return "not an OpenCV matrix (rows and cols must be integers, dt a type, data a list)";
    const long long r = static_cast<int>(rows), c = static_cast<int>(cols);
    const int perElement = valuesPerElement(static_cast<std::string>(dt));
    if (r < 0 || c < 0 || r * c > maxElements)
        return "a matrix of " + std::to_string(r) + "x" + std::to_string(c) +
               " is not what this file holds";
    if (perElement <= 0) return "dt '" + static_cast<std::string>(dt) + "' is not an OpenCV type";
    if (static_cast<long long>(data.size()) != r * c * perElement)
        return "data holds " + std::to_string(data.size()) + " values, rows x cols says " +
               std::to_string(r * c * perElement);
    return {};
}

namespace {

// A calibration file is a few KB; the per-view errors of a thousand views are about 100 KB.
constexpr std::size_t kMaxCalibrationBytes = 1u << 20;
// OpenCV's YAML parser reads a line into a buffer of at least 9 KB, and a string is at most
// 4096 characters (CV_FS_MAX_LEN): a longer line is no calibration file's.
constexpr std::size_t kMaxLineLength = 4096;
// Nesting levels a text may open: far below the depth at which OpenCV's parsers overflow an
// 8 MB stack (20,000 levels still parse, with or without AddressSanitizer; 50,000 crash).
constexpr long kMaxOpeners = 4096;

bool blankOrComment(std::string_view rest) {
    const std::size_t first = rest.find_first_not_of(' ');
    return first == std::string_view::npos || rest[first] == '#' || rest[first] == '\r';
}

}  // namespace

std::string opencvTextProblem(const std::string& text) {
    if (text.size() > kMaxCalibrationBytes)
        return std::to_string(text.size()) +
               " bytes is more than a calibration file holds (at most 1 MiB)";
    if (text.find('\0') != std::string::npos) return "holds a NUL byte (not a text file)";
    // OpenCV's YAML, JSON and XML parsers recurse once per nesting level, and overflow the stack
    // at some 50,000 levels (a 50 KB file of '['). Every '[', '{' and '<' may open a level.
    const auto openers = std::count_if(text.begin(), text.end(),
                                       [](char c) { return c == '[' || c == '{' || c == '<'; });
    if (openers > kMaxOpeners)
        return "holds " + std::to_string(openers) + " '[', '{' and '<' (at most " +
               std::to_string(kMaxOpeners) + ": a calibration file has a few dozen)";
    std::string_view body = text;
    if (body.starts_with("\xEF\xBB\xBF")) body.remove_prefix(3);  // UTF-8 byte order mark
    // OpenCV tells the format from the first bytes: %YAML, <?xml or {.
    if (!body.starts_with("%YAML")) return {};
    bool inDocument = false, marker = false;
    std::size_t lineNumber = 0;
    for (std::size_t start = 0; start < body.size();) {
        std::size_t end = body.find('\n', start);
        if (end == std::string_view::npos) end = body.size();
        const std::string_view line = body.substr(start, end - start);
        start = end + 1;
        ++lineNumber;
        const auto where = [lineNumber] { return "line " + std::to_string(lineNumber) + ": "; };
        if (line.size() > kMaxLineLength)
            return where() + "longer than " + std::to_string(kMaxLineLength) + " characters";
        if (line.starts_with("..."))
            return where() + "'...' ends the YAML document, and a calibration file is one document";
        if (inDocument || lineNumber == 1) continue;  // line 1: the %YAML directive
        const std::size_t first = line.find_first_not_of(' ');
        if (blankOrComment(line) || line[first] == '%') continue;  // a directive
        if (!marker && line.substr(first).starts_with("---")) {
            if (!blankOrComment(line.substr(first + 3)))
                return where() + "the document starts on the line after '---', not on it";
            marker = true;
            continue;
        }
        const char c = line[0];
        if (first != 0 || !(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
            return where() +
                   "the top level of a calibration file is a map whose keys start at the first "
                   "column";
        inDocument = true;
    }
    return {};
}

Result<std::string> readCalibrationText(const std::string& path) {
    using R = Result<std::string>;
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error))
        return R::failure(path + ": cannot be opened (no such file)");
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (!error && size > kMaxCalibrationBytes)
        return R::failure(path + ": " + std::to_string(size) +
                          " bytes is more than a calibration file holds (at most 1 MiB)");
    std::ifstream in(path, std::ios::binary);
    if (!in) return R::failure(path + ": cannot be opened: " + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return R::failure(path + ": cannot be read");
    return text.str();
}

Status writeYamlAtomically(const std::string& path,
                           const std::function<void(cv::FileStorage&)>& write) {
    // Written in memory, then through the syncing helper: FileStorage itself does not report a
    // failed write (a full disk would leave a truncated file to be renamed into place).
    std::string text;
    try {
        cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY |
                                        cv::FileStorage::FORMAT_YAML);
        if (!fs.isOpened()) return Status::failure(path + ": cannot be written");
        write(fs);
        text = fs.releaseAndGetString();
    } catch (const cv::Exception& e) {
        return Status::failure(path + ": cannot be written: " + e.err);
    }
    return writeFileAtomically(path, text);
}

Status writeStereoCalibration(const StereoCalibration& c, const std::string& path) {
    return writeYamlAtomically(path, [&c](cv::FileStorage& fs) {
        const std::time_t now = std::time(nullptr);
        char stamp[32];
        std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
        fs << "calibration_time" << stamp;
        fs << "board_kind" << boardKindName(c.board.kind);
        fs << "board_cols" << c.board.cols << "board_rows" << c.board.rows;
        fs << "board_square_mm" << c.board.squareMm;
        if (c.board.kind == BoardKind::Charuco)
            fs << "board_marker_mm" << c.board.markerMm << "board_dictionary" << c.board.dictionary;
        fs << "image_width" << c.imageSize.width << "image_height" << c.imageSize.height;
        fs << "K1" << c.K1 << "D1" << c.D1 << "K2" << c.K2 << "D2" << c.D2;
        fs << "R" << c.R << "T" << c.T << "E" << c.E << "F" << c.F;
        fs << "R1" << c.R1 << "R2" << c.R2 << "P1" << c.P1 << "P2" << c.P2 << "Q" << c.Q;
        fs << "rms" << c.rms;
        fs << "intrinsics_fixed" << static_cast<int>(c.intrinsicsFixed);
        if (!c.intrinsicsFixed) fs << "left_rms" << c.leftRms << "right_rms" << c.rightRms;
        fs << "epipolar_rms_px" << c.epipolarRmsPx;
        fs << "view_names"
           << "[";
        for (const auto& v : c.views) fs << v.name;
        fs << "]";
        // One row per view: corners, left RMS px, right RMS px, epipolar RMS px, epipolar max px.
        cv::Mat errors(static_cast<int>(c.views.size()), 5, CV_64F);
        for (int i = 0; i < errors.rows; ++i) {
            const ViewError& v = c.views[static_cast<std::size_t>(i)];
            errors.at<double>(i, 0) = v.corners;
            errors.at<double>(i, 1) = v.leftPx;
            errors.at<double>(i, 2) = v.rightPx;
            errors.at<double>(i, 3) = v.epipolarRmsPx;
            errors.at<double>(i, 4) = v.epipolarMaxPx;
        }
        fs << "per_view_errors" << errors;
    });
}

namespace {

// The fields of an opened calibration file; `path` names it in messages.
Result<StereoCalibration> readStereoFields(const cv::FileStorage& fs, const std::string& path) {
    using R = Result<StereoCalibration>;
    FieldReader in(fs, path);
    StereoCalibration c;
    c.imageSize.width = static_cast<int>(in.number("image_width", 1, 100000));
    c.imageSize.height = static_cast<int>(in.number("image_height", 1, 100000));
    c.K1 = in.matrix("K1", 3, 3);
    in.cameraMatrix("K1", c.K1, c.imageSize);
    c.D1 = in.distortion("D1");
    c.K2 = in.matrix("K2", 3, 3);
    in.cameraMatrix("K2", c.K2, c.imageSize);
    c.D2 = in.distortion("D2");
    c.R = in.matrix("R", 3, 3);
    in.rotation("R", c.R);
    c.T = in.matrix("T", 3, 1);
    if (!in.failed() && cv::norm(c.T) < 1e-6) in.fail("T", "the baseline is zero");
    c.R1 = in.matrix("R1", 3, 3);
    in.rotation("R1", c.R1);
    c.R2 = in.matrix("R2", 3, 3);
    in.rotation("R2", c.R2);
    c.P1 = in.matrix("P1", 3, 4);
    c.P2 = in.matrix("P2", 3, 4);
    c.Q = in.matrix("Q", 4, 4);
    if (!fs["E"].empty()) c.E = in.matrix("E", 3, 3);
    if (!fs["F"].empty()) c.F = in.matrix("F", 3, 3);
    c.rms = in.number("rms", 0.0, 1e6);
    if (in.failed()) return R::failure(in.problem());

    // Optional: what the file says about how it was made.
    if (!fs["board_cols"].empty()) {
        c.board.kind = static_cast<std::string>(fs["board_kind"]) == "charuco"
                           ? BoardKind::Charuco
                           : BoardKind::Chessboard;
        c.board.cols = static_cast<int>(fs["board_cols"]);
        c.board.rows = static_cast<int>(fs["board_rows"]);
        c.board.squareMm = static_cast<double>(fs["board_square_mm"]);
        if (c.board.kind == BoardKind::Charuco) {
            c.board.markerMm = static_cast<double>(fs["board_marker_mm"]);
            c.board.dictionary = static_cast<int>(fs["board_dictionary"]);
        }
        if (auto s = validate(c.board, path + ": board"); !s) return R::failure(s.message());
    }
    c.intrinsicsFixed = static_cast<int>(fs["intrinsics_fixed"]) != 0;
    if (!fs["left_rms"].empty()) c.leftRms = in.number("left_rms", 0.0, 1e6);
    if (!fs["right_rms"].empty()) c.rightRms = in.number("right_rms", 0.0, 1e6);
    if (!fs["epipolar_rms_px"].empty()) c.epipolarRmsPx = in.number("epipolar_rms_px", 0.0, 1e6);
    if (!fs["per_view_errors"].empty()) {
        const cv::Mat errors = in.matrix("per_view_errors", -1, 5);
        std::vector<std::string> names;
        if (!fs["view_names"].empty()) fs["view_names"] >> names;
        if (!in.failed() && !names.empty() && names.size() != static_cast<std::size_t>(errors.rows))
            in.fail("view_names", std::to_string(names.size()) + " names for " +
                                      std::to_string(errors.rows) + " rows of per_view_errors");
        for (int i = 0; !in.failed() && i < errors.rows; ++i) {
            ViewError v;
            v.name = names.empty() ? "view " + std::to_string(i + 1)
                                   : names[static_cast<std::size_t>(i)];
            v.corners = static_cast<int>(errors.at<double>(i, 0));
            v.leftPx = errors.at<double>(i, 1);
            v.rightPx = errors.at<double>(i, 2);
            v.epipolarRmsPx = errors.at<double>(i, 3);
            v.epipolarMaxPx = errors.at<double>(i, 4);
            c.views.push_back(v);
        }
    }
    if (in.failed()) return R::failure(in.problem());
    return c;
}

// OpenCV throws from the parser and from a node read as the wrong type (a string where a list
// of names is expected): either is the file's fault, answered as a problem of the file.
Result<StereoCalibration> readStereoStorage(cv::FileStorage& fs, const std::string& path) {
    using R = Result<StereoCalibration>;
    try {
        if (!fs.isOpened()) return R::failure(path + ": cannot be opened");
        return readStereoFields(fs, path);
    } catch (const cv::Exception& e) {
        return R::failure(path + ": not a valid OpenCV YAML/XML calibration file: " + e.err);
    } catch (const std::exception& e) {
        return R::failure(path + ": not a valid OpenCV YAML/XML calibration file: " + e.what());
    }
}

}  // namespace

// The file is read whole and parsed from memory, through the same checks as the fuzzed text.
Result<StereoCalibration> readStereoCalibration(const std::string& path) {
    using R = Result<StereoCalibration>;
    auto text = readCalibrationText(path);
    if (!text) return R::failure(text.error());
    return parseStereoCalibration(text.value(), path);
}

Result<StereoCalibration> parseStereoCalibration(const std::string& text,
                                                 const std::string& sourceName) {
    using R = Result<StereoCalibration>;
    if (const std::string problem = opencvTextProblem(text); !problem.empty())
        return R::failure(sourceName + ": " + problem);
    cv::FileStorage fs;
    try {
        fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    } catch (const cv::Exception& e) {
        return R::failure(sourceName + ": not an OpenCV YAML/XML file: " + e.err);
    } catch (const std::exception& e) {
        // OpenCV's parser also throws standard exceptions (found by fuzzing).
        return R::failure(sourceName + ": not an OpenCV YAML/XML file: " + e.what());
    }
    return readStereoStorage(fs, sourceName);
}

}  // namespace vgr::calib
