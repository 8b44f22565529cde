#pragma once
// Reads one JSON object of a configuration file (scene, cell, gain profile, limits) field by
// field, checking types and ranges, and records every problem with the field's JSON path (e.g.
// `objects[3].motion.period_s`), so a bad file is answered with all that is wrong with it at
// once, one `SOURCE: PATH: problem` line each. Keys no accessor asked for are refused.

#include "core/common/Status.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace vgr {

// Collected problems of one source; each message already names the source and the field.
class JsonProblems {
  public:
    explicit JsonProblems(std::string source) : source_(std::move(source)) {}
    void add(const std::string& path, const std::string& problem);
    bool empty() const { return messages_.empty(); }
    std::size_t count() const { return messages_.size(); }
    const std::vector<std::string>& messages() const { return messages_; }
    std::string joined() const;  // one problem per line
    const std::string& source() const { return source_; }

  private:
    std::string source_;
    std::vector<std::string> messages_;
};

// An allowed interval for a number; open ends exclude the bound.
struct NumberRange {
    double lo = -1e300;
    double hi = 1e300;
    bool loOpen = false;
    bool hiOpen = false;
    static NumberRange any() { return {}; }
    static NumberRange positive() { return {0.0, 1e300, true, false}; }
    static NumberRange nonNegative() { return {0.0, 1e300, false, false}; }
    static NumberRange closed(double lo, double hi) { return {lo, hi, false, false}; }
    bool contains(double v) const;
    std::string describe() const;
};

class JsonReader {
  public:
    // `node` must be a JSON object; check with expectObject() first.
    JsonReader(const nlohmann::json& node, std::string path, JsonProblems& errors);

    // True (and records a problem if not) when `node` at `path` is an object.
    static bool expectObject(const nlohmann::json& node, const std::string& path,
                             JsonProblems& errors);

    bool has(const char* key) const;
    std::string childPath(const char* key) const;
    const nlohmann::json* child(const char* key);  // marks the key as known

    // Each returns the value if present and valid; `fallback` if absent and optional. A problem
    // (missing, wrong type, out of range) is recorded and yields the fallback.
    double number(const char* key, double fallback, NumberRange range, bool required = false);
    int integer(const char* key, int fallback, NumberRange range, bool required = false);
    bool boolean(const char* key, bool fallback);
    std::string string(const char* key, const std::string& fallback, bool required = false);
    // An enum as a string among `allowed`; returns the index into `allowed`.
    int choice(const char* key, const std::vector<std::string>& allowed, int fallback,
               bool required = false);
    // A fixed-length array of numbers, every element in `range`.
    std::optional<std::vector<double>> numbers(const char* key, std::size_t minCount,
                                               std::size_t maxCount, NumberRange range,
                                               bool required = false);
    Eigen::Vector2d vector2(const char* key, const Eigen::Vector2d& fallback, NumberRange range,
                            bool required = false);
    Eigen::Vector3d vector3(const char* key, const Eigen::Vector3d& fallback, NumberRange range,
                            bool required = false);

    // Records every key that no accessor asked for as unknown.
    void rejectUnknownKeys();

    const std::string& path() const { return path_; }
    JsonProblems& errors() { return errors_; }

  private:
    const nlohmann::json* lookup(const char* key, bool required);
    std::optional<double> toNumber(const nlohmann::json& v, const std::string& path,
                                   NumberRange range);

    const nlohmann::json& node_;
    std::string path_;
    JsonProblems& errors_;
    std::set<std::string> known_;
};

std::string jsonTypeName(const nlohmann::json& v);

// Parses JSON text; a syntax error is answered as `SOURCE: line L, column C: not valid JSON: ...`.
Result<nlohmann::json> parseJsonText(const std::string& text, const std::string& sourceName);
// Reads a whole file as text; the message names the file and why it could not be read.
Result<std::string> readTextFile(const std::string& path, const std::string& what);

}  // namespace vgr
