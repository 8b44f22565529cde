#pragma once
// Reads one JSON object of a scene file field by field, checking types and ranges, and records
// every problem with the field's JSON path (e.g. `objects[3].motion.period_s`), so a bad file
// is answered with all that is wrong with it at once.

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace vgr::sim {

// Collected problems of one scene source; each message already names the source and the field.
class SceneErrors {
  public:
    explicit SceneErrors(std::string source) : source_(std::move(source)) {}
    void add(const std::string& path, const std::string& problem);
    bool empty() const { return messages_.empty(); }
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

class SceneJsonReader {
  public:
    // `node` must be a JSON object; check with expectObject() first.
    SceneJsonReader(const nlohmann::json& node, std::string path, SceneErrors& errors);

    // True (and records a problem if not) when `node` at `path` is an object.
    static bool expectObject(const nlohmann::json& node, const std::string& path,
                             SceneErrors& errors);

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
    SceneErrors& errors() { return errors_; }

  private:
    const nlohmann::json* lookup(const char* key, bool required);
    std::optional<double> toNumber(const nlohmann::json& v, const std::string& path,
                                   NumberRange range);

    const nlohmann::json& node_;
    std::string path_;
    SceneErrors& errors_;
    std::set<std::string> known_;
};

std::string jsonTypeName(const nlohmann::json& v);

}  // namespace vgr::sim
