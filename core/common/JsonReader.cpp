#include "core/common/JsonReader.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vgr {

namespace {

std::string formatNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// Line and column of a byte offset, for syntax errors.
std::pair<std::size_t, std::size_t> lineColumn(const std::string& text, std::size_t byte) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return {line, column};
}

}  // namespace

Result<nlohmann::json> parseJsonText(const std::string& text, const std::string& sourceName) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        const auto [line, column] = lineColumn(text, e.byte > 0 ? e.byte - 1 : 0);
        std::string what = e.what();
        // nlohmann prefixes its own position; keep the part that says what is wrong.
        if (const auto pos = what.find("syntax error"); pos != std::string::npos)
            what = what.substr(pos);
        return Result<nlohmann::json>::failure(sourceName + ": line " + std::to_string(line) +
                                               ", column " + std::to_string(column) +
                                               ": not valid JSON: " + what);
    } catch (const nlohmann::json::exception& e) {
        // A number too large for a double (1e400) is an out_of_range error, not a parse error.
        return Result<nlohmann::json>::failure(sourceName + ": not valid JSON: " + e.what());
    }
}

Result<std::string> readTextFile(const std::string& path, const std::string& what) {
    using R = Result<std::string>;
    // Configuration files are small; a device (/dev/zero) or a huge file is a wrong path.
    constexpr std::uintmax_t kMaxBytes = 64u << 20;
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (!error && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
        return R::failure("cannot open " + what + " '" + path + "': not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) return R::failure("cannot open " + what + " '" + path + "': " + std::strerror(errno));
    const auto size = std::filesystem::file_size(path, error);
    if (!error && size > kMaxBytes)
        return R::failure(what + " '" + path + "': " + std::to_string(size) +
                          " bytes is too large for a configuration file (at most 64 MiB)");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void JsonProblems::add(const std::string& path, const std::string& problem) {
    messages_.push_back(source_ + ": " + (path.empty() ? std::string("(top level)") : path) + ": " +
                        problem);
}

std::string JsonProblems::joined() const {
    std::string out;
    for (const auto& m : messages_) {
        if (!out.empty()) out += '\n';
        out += m;
    }
    return out;
}

bool NumberRange::contains(double v) const {
    if (loOpen ? v <= lo : v < lo) return false;
    if (hiOpen ? v >= hi : v > hi) return false;
    return true;
}

std::string NumberRange::describe() const {
    const bool hasLo = lo > -1e299;
    const bool hasHi = hi < 1e299;
    if (hasLo && hasHi) {
        return std::string("must be in ") + (loOpen ? "(" : "[") + formatNumber(lo) + ", " +
               formatNumber(hi) + (hiOpen ? ")" : "]");
    }
    if (hasLo) return std::string("must be ") + (loOpen ? "> " : ">= ") + formatNumber(lo);
    if (hasHi) return std::string("must be ") + (hiOpen ? "< " : "<= ") + formatNumber(hi);
    return "must be a finite number";
}

std::string jsonTypeName(const nlohmann::json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "a boolean";
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "an array";
    if (v.is_object()) return "an object";
    return "an unsupported value";
}

JsonReader::JsonReader(const nlohmann::json& node, std::string path, JsonProblems& errors)
    : node_(node), path_(std::move(path)), errors_(errors) {}

bool JsonReader::expectObject(const nlohmann::json& node, const std::string& path,
                              JsonProblems& errors) {
    if (node.is_object()) return true;
    errors.add(path, "wrong type: expected an object, got " + jsonTypeName(node));
    return false;
}

bool JsonReader::has(const char* key) const { return node_.contains(key); }

std::string JsonReader::childPath(const char* key) const {
    return path_.empty() ? std::string(key) : path_ + "." + key;
}

const nlohmann::json* JsonReader::child(const char* key) {
    known_.insert(key);
    const auto it = node_.find(key);
    return it == node_.end() ? nullptr : &*it;
}

const nlohmann::json* JsonReader::lookup(const char* key, bool required) {
    const nlohmann::json* v = child(key);
    if (!v && required) errors_.add(childPath(key), "missing required field");
    return v;
}

std::optional<double> JsonReader::toNumber(const nlohmann::json& v, const std::string& path,
                                           NumberRange range) {
    if (!v.is_number()) {
        errors_.add(path, "wrong type: expected a number, got " + jsonTypeName(v));
        return std::nullopt;
    }
    const double d = v.get<double>();
    if (!std::isfinite(d) || !range.contains(d)) {
        errors_.add(path, "out of range: " + formatNumber(d) + " " + range.describe());
        return std::nullopt;
    }
    return d;
}

double JsonReader::number(const char* key, double fallback, NumberRange range, bool required) {
    const nlohmann::json* v = lookup(key, required);
    if (!v) return fallback;
    return toNumber(*v, childPath(key), range).value_or(fallback);
}

int JsonReader::integer(const char* key, int fallback, NumberRange range, bool required) {
    const nlohmann::json* v = lookup(key, required);
    if (!v) return fallback;
    if (!v->is_number_integer()) {
        errors_.add(childPath(key),
                    "wrong type: expected an integer, got " +
                        (v->is_number() ? std::string("a fractional number") : jsonTypeName(*v)));
        return fallback;
    }
    const auto d = toNumber(*v, childPath(key), range);
    return d ? static_cast<int>(*d) : fallback;
}

bool JsonReader::boolean(const char* key, bool fallback) {
    const nlohmann::json* v = lookup(key, false);
    if (!v) return fallback;
    if (!v->is_boolean()) {
        errors_.add(childPath(key), "wrong type: expected a boolean, got " + jsonTypeName(*v));
        return fallback;
    }
    return v->get<bool>();
}

std::string JsonReader::string(const char* key, const std::string& fallback, bool required) {
    const nlohmann::json* v = lookup(key, required);
    if (!v) return fallback;
    if (!v->is_string()) {
        errors_.add(childPath(key), "wrong type: expected a string, got " + jsonTypeName(*v));
        return fallback;
    }
    return v->get<std::string>();
}

int JsonReader::choice(const char* key, const std::vector<std::string>& allowed, int fallback,
                       bool required) {
    const nlohmann::json* v = lookup(key, required);
    if (!v) return fallback;
    if (!v->is_string()) {
        errors_.add(childPath(key), "wrong type: expected a string, got " + jsonTypeName(*v));
        return fallback;
    }
    const std::string s = v->get<std::string>();
    for (std::size_t i = 0; i < allowed.size(); ++i) {
        if (allowed[i] == s) return static_cast<int>(i);
    }
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    errors_.add(childPath(key), "unknown value '" + s + "' (expected one of: " + list + ")");
    return fallback;
}

std::optional<std::vector<double>> JsonReader::numbers(const char* key, std::size_t minCount,
                                                       std::size_t maxCount, NumberRange range,
                                                       bool required) {
    const nlohmann::json* v = lookup(key, required);
    if (!v) return std::nullopt;
    const std::string path = childPath(key);
    if (!v->is_array()) {
        errors_.add(path, "wrong type: expected an array of numbers, got " + jsonTypeName(*v));
        return std::nullopt;
    }
    if (v->size() < minCount || v->size() > maxCount) {
        const std::string expected =
            minCount == maxCount ? std::to_string(minCount)
                                 : std::to_string(minCount) + " to " + std::to_string(maxCount);
        errors_.add(path, "wrong length: expected " + expected + " numbers, got " +
                              std::to_string(v->size()));
        return std::nullopt;
    }
    std::vector<double> out;
    bool ok = true;
    for (std::size_t i = 0; i < v->size(); ++i) {
        const auto d = toNumber((*v)[i], path + "[" + std::to_string(i) + "]", range);
        ok = ok && d.has_value();
        out.push_back(d.value_or(0.0));
    }
    if (!ok) return std::nullopt;
    return out;
}

Eigen::Vector2d JsonReader::vector2(const char* key, const Eigen::Vector2d& fallback,
                                    NumberRange range, bool required) {
    const auto v = numbers(key, 2, 2, range, required);
    return v ? Eigen::Vector2d((*v)[0], (*v)[1]) : fallback;
}

Eigen::Vector3d JsonReader::vector3(const char* key, const Eigen::Vector3d& fallback,
                                    NumberRange range, bool required) {
    const auto v = numbers(key, 3, 3, range, required);
    return v ? Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]) : fallback;
}

void JsonReader::rejectUnknownKeys() {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
        if (known_.count(it.key())) continue;
        std::string list;
        for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
        errors_.add(childPath(it.key().c_str()), "unknown key (known keys here: " + list + ")");
    }
}

}  // namespace vgr
