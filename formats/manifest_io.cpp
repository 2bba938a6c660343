#include "formats/manifest_io.h"

#include <nlohmann/json.hpp>

#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

#include "formats/path_safety.h"

namespace fvss::formats {

namespace {

using Json = nlohmann::ordered_json;

Json level_json(const LevelInfo& level) {
  return Json{{"level", level.level},
              {"error_budget_m", level.error_budget_m},
              {"tile_size_m", level.tile_size_m},
              {"post_spacing_m", level.post_spacing_m},
              {"tile_count", level.tile_count},
              {"triangle_count", level.triangle_count},
              {"bytes", level.bytes},
              {"max_measured_error_m", level.max_measured_error_m}};
}

// A run as "row:first-last" (columns inclusive): one line of the manifest per run.
Json runs_json(const std::vector<TileRun>& runs) {
  Json out = Json::array();
  for (const TileRun& r : runs)
    out.push_back(std::to_string(r.y) + ":" + std::to_string(r.x0) + "-" + std::to_string(r.x1 - 1));
  return out;
}

Json source_json(const SourceInfo& source) {
  return Json{{"path", source.path}, {"sha256", source.sha256}, {"driver", source.driver}};
}

}  // namespace

std::string write_manifest_json(const Manifest& m) {
  Json levels = Json::array(), sources = Json::array();
  for (const LevelInfo& level : m.levels) levels.push_back(level_json(level));
  for (const SourceInfo& source : m.sources) sources.push_back(source_json(source));
  Json frame{{"origin_latitude_deg", m.frame.origin_latitude_deg},
             {"origin_longitude_deg", m.frame.origin_longitude_deg},
             {"proj_definition", m.frame.proj_definition}};
  // Only an aligned frame has them, so the manifests of local frames keep their bytes.
  if (m.frame.grid_rotation_deg != 0 || m.frame.grid_scale != 1) {
    frame["grid_rotation_deg"] = m.frame.grid_rotation_deg;
    frame["grid_scale"] = m.frame.grid_scale;
  }
  Json json{{"format_version", m.format_version},
                  {"name", m.name},
                  {"frame", frame},
                  {"root_origin_x_m", m.root_origin_x_m},
                  {"root_origin_y_m", m.root_origin_y_m},
                  {"root_size_m", m.root_size_m},
                  {"posts_per_side", m.posts_per_side},
                  {"data_min_x_m", m.data_min_x_m},
                  {"data_min_y_m", m.data_min_y_m},
                  {"data_max_x_m", m.data_max_x_m},
                  {"data_max_y_m", m.data_max_y_m},
                  {"min_height_m", m.min_height_m},
                  {"max_height_m", m.max_height_m},
                  {"levels", levels},
                  {"finest_tile_runs", runs_json(m.finest_tile_runs)},
                  {"tile_count", m.tile_count},
                  {"root_tile", m.root_tile},
                  {"sources", sources},
                  {"synthetic_detail", m.synthetic_detail},
                  {"build_options", m.build_options},
                  {"created_by", m.created_by}};
  if (m.vertex_units_per_post != 1) json["vertex_units_per_post"] = m.vertex_units_per_post;  // as for the frame's fit
  if (m.features) {
    const FeatureRecord& f = *m.features;
    json["features"] = Json{{"path", f.path},           {"sha256", f.sha256},       {"crs", f.crs},
                            {"heights", f.fit_to_terrain ? "fit" : "surveyed"}, {"max_shift_m", f.max_shift_m},
                            {"count", f.count},
                            {"band_m", f.band_m},       {"area_m2", f.area_m2},     {"posts", f.posts},
                            {"max_cut_m", f.max_cut_m}, {"max_fill_m", f.max_fill_m}, {"segments", f.segments}};
  }
  // Non-ASCII text is escaped so the file is plain ASCII; invalid UTF-8 is replaced, not thrown.
  return json.dump(2, ' ', true, Json::error_handler_t::replace) + "\n";
}

namespace {

using Value = nlohmann::json;

// Reads typed fields of one JSON object; the first problem is kept and later reads do nothing,
// so a parse reads every field and tests the outcome once.
class FieldReader {
 public:
  FieldReader(const Value& object, std::string path, std::optional<Error>& error)
      : object_(object), path_(std::move(path)), error_(error) {}

  void number(const char* key, double& out) {
    if (const Value* v = field(key, "a number", &Value::is_number)) {
      out = v->get<double>();
      if (!std::isfinite(out)) fail(key, "is not a finite number");
    }
  }
  void integer(const char* key, int& out) {
    if (const Value* v = field(key, "an integer", &Value::is_number_integer)) {
      const bool fits = v->is_number_unsigned() ? v->get<std::uint64_t>() <= std::numeric_limits<int>::max()
                                                : v->get<std::int64_t>() >= std::numeric_limits<int>::min();
      if (fits) out = v->get<int>();
      else fail(key, "is out of range");
    }
  }
  template <class U>
  void count(const char* key, U& out, std::uint64_t max = std::numeric_limits<U>::max()) {
    if (const Value* v = field(key, "an unsigned integer", &Value::is_number_unsigned)) {
      const std::uint64_t wide = v->get<std::uint64_t>();
      if (wide > max) fail(key, "is out of range");
      else out = static_cast<U>(wide);
    }
  }
  void text(const char* key, std::string& out) {
    if (const Value* v = field(key, "a string", &Value::is_string)) out = v->get<std::string>();
  }
  void boolean(const char* key, bool& out) {
    if (const Value* v = field(key, "true or false", &Value::is_boolean)) out = v->get<bool>();
  }
  const Value* object(const char* key) { return field(key, "an object", &Value::is_object); }
  const Value* array(const char* key) { return field(key, "an array", &Value::is_array); }

  std::string name(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  void fail(const char* key, const std::string& why) {
    if (!error_) error_ = Error{"manifest field " + name(key) + " " + why};
  }

 private:
  const Value* field(const char* key, const char* kind, bool (Value::*is_kind)() const noexcept) {
    if (error_) return nullptr;
    const auto it = object_.find(key);
    if (it == object_.end()) {
      fail(key, "is missing");
      return nullptr;
    }
    if (!((*it).*is_kind)()) {
      fail(key, std::string("is not ") + kind);
      return nullptr;
    }
    return &*it;
  }

  const Value& object_;
  std::string path_;
  std::optional<Error>& error_;
};

bool is_sha256_hex(const std::string& text) {
  if (text.size() != 64) return false;
  for (const char c : text)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

void read_frame(FieldReader& top, Manifest& m, std::optional<Error>& error) {
  const Value* frame = top.object("frame");
  if (!frame) return;
  FieldReader in(*frame, "frame", error);
  in.number("origin_latitude_deg", m.frame.origin_latitude_deg);
  in.number("origin_longitude_deg", m.frame.origin_longitude_deg);
  in.text("proj_definition", m.frame.proj_definition);
  if (frame->contains("grid_rotation_deg") || frame->contains("grid_scale")) {
    in.number("grid_rotation_deg", m.frame.grid_rotation_deg);
    in.number("grid_scale", m.frame.grid_scale);
    if (std::abs(m.frame.grid_rotation_deg) > 10) in.fail("grid_rotation_deg", "is outside -10..10");
    if (!(m.frame.grid_scale > 0.9 && m.frame.grid_scale < 1.1)) in.fail("grid_scale", "is outside 0.9..1.1");
  }
  if (std::abs(m.frame.origin_latitude_deg) > 90) in.fail("origin_latitude_deg", "is outside -90..90");
  if (std::abs(m.frame.origin_longitude_deg) > 180) in.fail("origin_longitude_deg", "is outside -180..180");
}

void read_levels(FieldReader& top, Manifest& m, std::optional<Error>& error) {
  const Value* levels = top.array("levels");
  if (!levels) return;
  for (std::size_t i = 0; i < levels->size() && !error; ++i) {
    const std::string path = "levels[" + std::to_string(i) + "]";
    if (!(*levels)[i].is_object()) {
      error = Error{"manifest field " + path + " is not an object"};
      return;
    }
    FieldReader in((*levels)[i], path, error);
    LevelInfo level;
    in.integer("level", level.level);
    in.number("error_budget_m", level.error_budget_m);
    in.number("tile_size_m", level.tile_size_m);
    in.number("post_spacing_m", level.post_spacing_m);
    in.count("tile_count", level.tile_count);
    in.count("triangle_count", level.triangle_count);
    in.count("bytes", level.bytes);
    in.number("max_measured_error_m", level.max_measured_error_m);
    if (!error && level.level != static_cast<int>(i))
      in.fail("level", "is " + std::to_string(level.level) + ", expected " + std::to_string(i));
    m.levels.push_back(level);
  }
}

// Reads "row:first-last" (decimal, columns inclusive) strictly: nothing before, between or after.
std::optional<TileRun> parse_run(const std::string& text) {
  std::uint32_t y = 0, first = 0, last = 0;
  const char* p = text.data();
  const char* end = text.data() + text.size();
  const auto number = [&](std::uint32_t& out) {
    if (p == end || *p < '0' || *p > '9') return false;
    const auto [next, ec] = std::from_chars(p, end, out);
    p = next;
    return ec == std::errc();
  };
  const auto literal = [&](char c) { return p != end && *p++ == c; };
  if (!number(y) || !literal(':') || !number(first) || !literal('-') || !number(last) || p != end) return std::nullopt;
  if (last == std::numeric_limits<std::uint32_t>::max()) return std::nullopt;
  return TileRun{y, first, last + 1};
}

// Runs in increasing (row, first column) order, first <= last, not overlapping: a fuzzed
// manifest cannot describe a tile twice.
void read_tile_runs(FieldReader& top, Manifest& m, std::optional<Error>& error) {
  const Value* runs = top.array("finest_tile_runs");
  if (!runs) return;
  for (std::size_t i = 0; i < runs->size() && !error; ++i) {
    const Value& r = (*runs)[i];
    const std::string path = "finest_tile_runs[" + std::to_string(i) + "]";
    const std::optional<TileRun> run = r.is_string() ? parse_run(r.get<std::string>()) : std::nullopt;
    if (!run) {
      error = Error{"manifest field " + path + " is not a run \"row:first-last\" of tile indices"};
      return;
    }
    const bool ordered = m.finest_tile_runs.empty() || run->y > m.finest_tile_runs.back().y ||
                         (run->y == m.finest_tile_runs.back().y && run->x0 > m.finest_tile_runs.back().x1);
    if (run->x0 >= run->x1 || !ordered) {
      error = Error{"manifest field " + path + " is empty, overlaps or is out of order"};
      return;
    }
    m.finest_tile_runs.push_back(*run);
  }
}

void read_sources(FieldReader& top, Manifest& m, std::optional<Error>& error) {
  const Value* sources = top.array("sources");
  if (!sources) return;
  for (std::size_t i = 0; i < sources->size() && !error; ++i) {
    const std::string path = "sources[" + std::to_string(i) + "]";
    if (!(*sources)[i].is_object()) {
      error = Error{"manifest field " + path + " is not an object"};
      return;
    }
    FieldReader in((*sources)[i], path, error);
    SourceInfo source;
    in.text("path", source.path);
    in.text("sha256", source.sha256);
    in.text("driver", source.driver);
    if (!error && !is_sha256_hex(source.sha256)) in.fail("sha256", "is not 64 hexadecimal digits");
    m.sources.push_back(std::move(source));
  }
}

void read_features(const Value& json, Manifest& m, std::optional<Error>& error) {
  if (!json.contains("features")) return;
  if (!json["features"].is_object()) {
    error = Error{"manifest field features is not an object"};
    return;
  }
  FieldReader in(json["features"], "features", error);
  FeatureRecord f;
  in.text("path", f.path);
  in.text("sha256", f.sha256);
  in.text("crs", f.crs);
  std::string heights;
  in.text("heights", heights);
  if (!error && heights != "surveyed" && heights != "fit") in.fail("heights", "is neither \"surveyed\" nor \"fit\"");
  f.fit_to_terrain = heights == "fit";
  in.number("max_shift_m", f.max_shift_m);
  in.count("count", f.count);
  in.number("band_m", f.band_m);
  in.number("area_m2", f.area_m2);
  in.count("posts", f.posts);
  in.number("max_cut_m", f.max_cut_m);
  in.number("max_fill_m", f.max_fill_m);
  in.count("segments", f.segments);
  if (!error && !is_sha256_hex(f.sha256)) in.fail("sha256", "is not 64 hexadecimal digits");
  if (!error && (f.band_m < 0 || f.area_m2 < 0 || f.max_cut_m < 0 || f.max_fill_m < 0))
    in.fail("band_m", "or another amount is negative");
  m.features = std::move(f);
}

void check_geometry(FieldReader& in, const Manifest& m) {
  if (m.posts_per_side < 2) in.fail("posts_per_side", "is below 2");
  if (m.root_size_m <= 0) in.fail("root_size_m", "is not positive");
  if (m.data_min_x_m > m.data_max_x_m) in.fail("data_max_x_m", "is below data_min_x_m");
  if (m.data_min_y_m > m.data_max_y_m) in.fail("data_max_y_m", "is below data_min_y_m");
  if (m.min_height_m > m.max_height_m) in.fail("max_height_m", "is below min_height_m");
  if (m.levels.size() > kMaxTileLevel + 1) in.fail("levels", "has more than 25 levels");
  if (Status path = check_reference_path(m.root_tile); !path) in.fail("root_tile", "is unsafe: " + path.error());
}

}  // namespace

Result<Manifest> parse_manifest_json(std::string_view text) {
  Value json;
  try {
    json = Value::parse(text);
  } catch (const Value::exception& e) {
    // Syntax errors are parse_error, a number beyond double is out_of_range (found by
    // fuzz_manifest); e.what() is "[json.exception.parse_error.101] parse error at line 3, ...".
    std::string what = e.what();
    const auto start = what.find("] ");
    if (start != std::string::npos) what.erase(0, start + 2);
    for (char& c : what)
      if (static_cast<unsigned char>(c) < 0x20) c = ' ';  // one line, whatever the input held
    return Error{"manifest.json is not JSON: " + what};
  }
  if (!json.is_object()) return Error{"manifest.json is not a JSON object"};
  std::optional<Error> error;
  FieldReader in(json, "", error);
  Manifest m;
  in.integer("format_version", m.format_version);
  if (!error && (m.format_version < kOldestManifestFormatVersion || m.format_version > kManifestFormatVersion))
    return Error{"unsupported manifest format version " + std::to_string(m.format_version) + " (this build reads versions " +
                 std::to_string(kOldestManifestFormatVersion) + " to " + std::to_string(kManifestFormatVersion) + ")"};
  in.text("name", m.name);
  read_frame(in, m, error);
  in.number("root_origin_x_m", m.root_origin_x_m);
  in.number("root_origin_y_m", m.root_origin_y_m);
  in.number("root_size_m", m.root_size_m);
  in.count("posts_per_side", m.posts_per_side);
  if (json.contains("vertex_units_per_post")) {
    in.count("vertex_units_per_post", m.vertex_units_per_post, 1u << 10);
    if (!error && !std::has_single_bit(m.vertex_units_per_post))
      in.fail("vertex_units_per_post", "is not a power of two from 1 to 1024");
  }
  in.number("data_min_x_m", m.data_min_x_m);
  in.number("data_min_y_m", m.data_min_y_m);
  in.number("data_max_x_m", m.data_max_x_m);
  in.number("data_max_y_m", m.data_max_y_m);
  in.number("min_height_m", m.min_height_m);
  in.number("max_height_m", m.max_height_m);
  read_levels(in, m, error);
  if (m.format_version >= 2) read_tile_runs(in, m, error);
  in.count("tile_count", m.tile_count);
  in.text("root_tile", m.root_tile);
  read_sources(in, m, error);
  in.boolean("synthetic_detail", m.synthetic_detail);
  read_features(json, m, error);
  in.text("build_options", m.build_options);
  in.text("created_by", m.created_by);
  if (!error) check_geometry(in, m);
  if (error) return *error;
  return m;
}

}  // namespace fvss::formats
