#include "runtime/fdm_io/json_reader.h"

#include <cmath>
#include <sstream>

namespace fvss::fdm_io {
namespace {
const nlohmann::json kEmptyObject = nlohmann::json::object();

std::string describe(const Range& r) {
  std::ostringstream s;
  if (r.min == kPositive.min) {
    s << "positive";
  } else {
    s << "within [" << r.min << ", " << r.max << "]";
  }
  return s.str();
}
}  // namespace

ObjectReader::ObjectReader(const nlohmann::json& j, std::string path, std::shared_ptr<ErrorSink> sink)
    : json_(&j), path_(std::move(path)), sink_(std::move(sink)) {
  if (!j.is_object()) {
    sink_->fail((path_.empty() ? std::string("the file") : path_) + " must be a JSON object");
    json_ = &kEmptyObject;
  }
}

bool ObjectReader::has(const char* key) const { return json_->contains(key); }

const nlohmann::json* ObjectReader::get(const char* key, bool required) {
  used_.insert(key);
  if (failed()) return nullptr;
  const auto it = json_->find(key);
  if (it == json_->end()) {
    if (required) sink_->fail("missing field " + field(key));
    return nullptr;
  }
  return &*it;
}

double ObjectReader::number(const char* key, Range range) {
  const nlohmann::json* v = get(key, true);
  if (!v) return 0;
  if (!v->is_number()) {
    sink_->fail(field(key) + ": expected a number");
    return 0;
  }
  const double x = v->get<double>();
  if (!std::isfinite(x) || x < range.min || x > range.max) {
    sink_->fail(field(key) + ": " + v->dump() + " is not " + describe(range));
    return 0;
  }
  return x;
}

double ObjectReader::number_or(const char* key, double fallback, Range range) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return number(key, range);
}

bool ObjectReader::boolean_or(const char* key, bool fallback) {
  const nlohmann::json* v = get(key, false);
  if (!v) return fallback;
  if (!v->is_boolean()) {
    sink_->fail(field(key) + ": expected true or false");
    return fallback;
  }
  return v->get<bool>();
}

std::string ObjectReader::text(const char* key) {
  const nlohmann::json* v = get(key, true);
  if (!v) return {};
  if (!v->is_string()) {
    sink_->fail(field(key) + ": expected a string");
    return {};
  }
  return v->get<std::string>();
}

std::string ObjectReader::text_or(const char* key, const std::string& fallback) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return text(key);
}

std::vector<std::string> ObjectReader::keys() const {
  std::vector<std::string> out;
  if (json_->is_object())
    for (const auto& item : json_->items()) out.push_back(item.key());
  return out;
}

std::vector<std::string> ObjectReader::texts_or(const char* key) {
  const nlohmann::json* v = get(key, false);
  std::vector<std::string> out;
  if (!v) return out;
  if (!v->is_array()) {
    sink_->fail(field(key) + ": expected an array of strings");
    return out;
  }
  for (const auto& e : *v) {
    if (!e.is_string()) {
      sink_->fail(field(key) + ": expected an array of strings");
      return {};
    }
    out.push_back(e.get<std::string>());
  }
  return out;
}

int ObjectReader::choice(const char* key, const std::vector<std::string>& choices, int fallback) {
  if (fallback >= 0 && !has(key)) {
    used_.insert(key);
    return fallback;
  }
  const std::string value = text(key);
  if (failed()) return fallback < 0 ? 0 : fallback;
  for (std::size_t i = 0; i < choices.size(); ++i)
    if (choices[i] == value) return static_cast<int>(i);
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  sink_->fail(field(key) + ": '" + value + "' is not one of " + list);
  return fallback < 0 ? 0 : fallback;
}

std::vector<double> ObjectReader::numbers(const char* key, std::size_t min_size) {
  const nlohmann::json* v = get(key, true);
  if (!v) return {};
  if (!v->is_array() || v->size() < min_size) {
    sink_->fail(field(key) + ": expected an array of at least " + std::to_string(min_size) + " numbers");
    return {};
  }
  std::vector<double> out;
  for (const auto& e : *v) {
    if (!e.is_number() || !std::isfinite(e.get<double>())) {
      sink_->fail(field(key) + ": expected an array of finite numbers");
      return {};
    }
    out.push_back(e.get<double>());
  }
  return out;
}

Eigen::Vector3d ObjectReader::vector3(const char* key) {
  const std::vector<double> v = numbers(key, 3);
  if (failed()) return Eigen::Vector3d::Zero();
  if (v.size() != 3) {
    sink_->fail(field(key) + ": expected [x, y, z]");
    return Eigen::Vector3d::Zero();
  }
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d ObjectReader::vector3_or(const char* key, const Eigen::Vector3d& fallback) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return vector3(key);
}

ObjectReader ObjectReader::object(const char* key) {
  const nlohmann::json* v = get(key, true);
  return ObjectReader(v ? *v : kEmptyObject, field(key), sink_);
}

std::optional<ObjectReader> ObjectReader::optional_object(const char* key) {
  const nlohmann::json* v = get(key, false);
  if (!v) return std::nullopt;
  return ObjectReader(*v, field(key), sink_);
}

std::vector<ObjectReader> ObjectReader::objects(const char* key) {
  const nlohmann::json* v = get(key, true);
  std::vector<ObjectReader> out;
  if (!v) return out;
  if (!v->is_array()) {
    sink_->fail(field(key) + ": expected an array of objects");
    return out;
  }
  for (std::size_t i = 0; i < v->size(); ++i)
    out.emplace_back((*v)[i], field(key) + "[" + std::to_string(i) + "]", sink_);
  return out;
}

void ObjectReader::finish() {
  if (failed()) return;
  for (auto it = json_->begin(); it != json_->end(); ++it)
    if (!used_.count(it.key())) {
      sink_->fail("unknown field " + field(it.key().c_str()));
      return;
    }
}

}  // namespace fvss::fdm_io
