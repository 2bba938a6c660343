#include "pipeline/build/manifest_json.h"

#include <nlohmann/json.hpp>

namespace fvss::pipeline {
namespace {

using nlohmann::json;

json level_json(const formats::LevelInfo& l) {
  return {{"level", l.level}, {"error_budget_m", l.error_budget_m}, {"tile_size_m", l.tile_size_m},
          {"post_spacing_m", l.post_spacing_m}, {"tile_count", l.tile_count}, {"triangle_count", l.triangle_count},
          {"bytes", l.bytes}, {"max_measured_error_m", l.max_measured_error_m}};
}

formats::LevelInfo level_from(const json& j) {
  formats::LevelInfo l;
  j.at("level").get_to(l.level);
  j.at("error_budget_m").get_to(l.error_budget_m);
  j.at("tile_size_m").get_to(l.tile_size_m);
  j.at("post_spacing_m").get_to(l.post_spacing_m);
  j.at("tile_count").get_to(l.tile_count);
  j.at("triangle_count").get_to(l.triangle_count);
  j.at("bytes").get_to(l.bytes);
  j.at("max_measured_error_m").get_to(l.max_measured_error_m);
  return l;
}

}  // namespace

std::string manifest_to_json(const formats::Manifest& m) {
  json levels = json::array(), sources = json::array();
  for (const auto& l : m.levels) levels.push_back(level_json(l));
  for (const auto& s : m.sources) sources.push_back({{"path", s.path}, {"sha256", s.sha256}, {"driver", s.driver}});
  const json j = {
      {"format_version", m.format_version},
      {"name", m.name},
      {"frame", {{"origin_latitude_deg", m.frame.origin_latitude_deg},
                 {"origin_longitude_deg", m.frame.origin_longitude_deg},
                 {"proj_definition", m.frame.proj_definition}}},
      {"root_origin_x_m", m.root_origin_x_m}, {"root_origin_y_m", m.root_origin_y_m}, {"root_size_m", m.root_size_m},
      {"posts_per_side", m.posts_per_side},
      {"data_min_x_m", m.data_min_x_m}, {"data_min_y_m", m.data_min_y_m},
      {"data_max_x_m", m.data_max_x_m}, {"data_max_y_m", m.data_max_y_m},
      {"min_height_m", m.min_height_m}, {"max_height_m", m.max_height_m},
      {"levels", levels}, {"tile_count", m.tile_count}, {"root_tile", m.root_tile}, {"sources", sources},
      {"synthetic_detail", m.synthetic_detail}, {"build_options", m.build_options}, {"created_by", m.created_by}};
  return j.dump(2) + "\n";
}

Result<formats::Manifest> manifest_from_json(const std::string& text) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Error{"manifest is not valid JSON"};
  formats::Manifest m;
  try {
    j.at("format_version").get_to(m.format_version);
    if (m.format_version > formats::kManifestFormatVersion)
      return Error{"manifest format version " + std::to_string(m.format_version) + " is newer than this reader (" +
                   std::to_string(formats::kManifestFormatVersion) + ")"};
    j.at("name").get_to(m.name);
    const json& f = j.at("frame");
    f.at("origin_latitude_deg").get_to(m.frame.origin_latitude_deg);
    f.at("origin_longitude_deg").get_to(m.frame.origin_longitude_deg);
    f.at("proj_definition").get_to(m.frame.proj_definition);
    j.at("root_origin_x_m").get_to(m.root_origin_x_m);
    j.at("root_origin_y_m").get_to(m.root_origin_y_m);
    j.at("root_size_m").get_to(m.root_size_m);
    j.at("posts_per_side").get_to(m.posts_per_side);
    j.at("data_min_x_m").get_to(m.data_min_x_m);
    j.at("data_min_y_m").get_to(m.data_min_y_m);
    j.at("data_max_x_m").get_to(m.data_max_x_m);
    j.at("data_max_y_m").get_to(m.data_max_y_m);
    j.at("min_height_m").get_to(m.min_height_m);
    j.at("max_height_m").get_to(m.max_height_m);
    for (const json& l : j.at("levels")) m.levels.push_back(level_from(l));
    j.at("tile_count").get_to(m.tile_count);
    j.at("root_tile").get_to(m.root_tile);
    for (const json& s : j.at("sources"))
      m.sources.push_back({s.at("path").get<std::string>(), s.at("sha256").get<std::string>(), s.at("driver").get<std::string>()});
    j.at("synthetic_detail").get_to(m.synthetic_detail);
    j.at("build_options").get_to(m.build_options);
    j.at("created_by").get_to(m.created_by);
  } catch (const json::exception& e) {
    return Error{std::string("manifest field missing or of the wrong type: ") + e.what()};
  }
  return m;
}

}  // namespace fvss::pipeline
