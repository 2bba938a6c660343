// Typed reading of a JSON object at the edge: every field is looked up by name once, checked
// for type and range, converted to SI, and its dotted path named in the error. The first error
// is kept and the rest of the reading becomes a no-op, so parsers read straight through and
// check once at the end. Unknown keys are errors too (a misspelt field is not silently ignored).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace fvss::fdm_io {

struct ErrorSink {
  std::optional<std::string> first;
  void fail(const std::string& message) {
    if (!first) first = message;
  }
};

struct Range {
  double min = -1e300, max = 1e300;
};
inline constexpr Range kPositive{1e-300, 1e300};
inline constexpr Range kNonNegative{0, 1e300};

class ObjectReader {
 public:
  // `j` must outlive the reader. A non-object `j` is reported as an error.
  ObjectReader(const nlohmann::json& j, std::string path, std::shared_ptr<ErrorSink> sink);

  bool has(const char* key) const;
  double number(const char* key, Range range = {});                   // required
  double number_or(const char* key, double fallback, Range range = {});
  bool boolean_or(const char* key, bool fallback);
  std::string text(const char* key);                                   // required
  std::string text_or(const char* key, const std::string& fallback);
  std::vector<std::string> texts_or(const char* key);  // optional array of strings
  std::vector<std::string> keys() const;               // of this object, in file order
  // One of `choices`; returns its index (required).
  int choice(const char* key, const std::vector<std::string>& choices, int fallback = -1);
  Eigen::Vector3d vector3(const char* key);                            // required [x, y, z]
  Eigen::Vector3d vector3_or(const char* key, const Eigen::Vector3d& fallback);
  std::vector<double> numbers(const char* key, std::size_t min_size);  // required array
  ObjectReader object(const char* key);                                // required
  std::optional<ObjectReader> optional_object(const char* key);
  std::vector<ObjectReader> objects(const char* key);                  // required array of objects
  // Reports the first key that no call above asked for.
  void finish();

  const std::string& path() const { return path_; }
  bool failed() const { return sink_->first.has_value(); }
  void fail(const std::string& what) { sink_->fail(path_ + ": " + what); }

 private:
  const nlohmann::json* get(const char* key, bool required);
  std::string field(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

  const nlohmann::json* json_;
  std::string path_;
  std::shared_ptr<ErrorSink> sink_;
  std::set<std::string> used_;
};

}  // namespace fvss::fdm_io
