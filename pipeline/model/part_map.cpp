#include "pipeline/model/part_map.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

#include "formats/database.h"
#include "formats/file_read.h"
#include "pipeline/model/node_transforms.h"

namespace fvss::pipeline {

namespace {

using nlohmann::json;

const std::map<std::string, formats::PartChannel> kChannels = {
    {"propeller", formats::PartChannel::kPropeller}, {"gear", formats::PartChannel::kGear},
    {"door", formats::PartChannel::kDoor},           {"aileron", formats::PartChannel::kAileron},
    {"elevator", formats::PartChannel::kElevator},   {"rudder", formats::PartChannel::kRudder},
    {"flaps", formats::PartChannel::kFlaps},
};

Result<Vec3f> vector3(const json& value, const std::string& field) {
  if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() || !value[2].is_number())
    return Error{field + ": expected an array of 3 numbers"};
  return Vec3f{value[0].get<float>(), value[1].get<float>(), value[2].get<float>()};
}

// "key" in radians/metres or "key_deg" in degrees; `fallback` when neither is there.
Result<std::optional<float>> angle(const json& part, const std::string& key, const std::string& field) {
  const bool plain = part.contains(key), degrees = part.contains(key + "_deg");
  if (plain && degrees) return Error{field + ": give " + key + " or " + key + "_deg, not both"};
  if (!plain && !degrees) return std::optional<float>{};
  const json& value = part[plain ? key : key + "_deg"];
  if (!value.is_number() || !std::isfinite(value.get<double>()))
    return Error{field + "." + (plain ? key : key + "_deg") + ": expected a number"};
  const double scale = degrees ? std::numbers::pi / 180 : 1.0;
  return std::optional<float>{static_cast<float>(value.get<double>() * scale)};
}

Result<PartSpec> part_of(const json& part, const std::string& field) {
  if (!part.is_object()) return Error{field + ": expected an object"};
  PartSpec spec;
  formats::PartMotion& m = spec.motion;
  if (!part.contains("channel") || !part["channel"].is_string()) return Error{field + ".channel: expected a name"};
  const auto channel = kChannels.find(part["channel"].get<std::string>());
  if (channel == kChannels.end())
    return Error{field + ".channel: '" + part["channel"].get<std::string>() +
                 "' is not one of propeller, gear, door, aileron, elevator, rudder, flaps"};
  m.channel = channel->second;
  if (part.contains("index")) {
    if (!part["index"].is_number_integer() || part["index"].get<int>() < 0 || part["index"].get<int>() > 255)
      return Error{field + ".index: expected an integer 0..255"};
    m.channel_index = static_cast<std::uint8_t>(part["index"].get<int>());
  }
  const std::string motion = part.value("motion", std::string("rotation"));
  if (motion != "rotation" && motion != "translation") return Error{field + ".motion: expected rotation or translation"};
  m.kind = motion == "rotation" ? formats::MotionKind::kRotation : formats::MotionKind::kTranslation;
  if (!part.contains("axis")) return Error{field + ".axis: missing"};
  auto axis = vector3(part["axis"], field + ".axis");
  if (!axis) return axis.take_error();
  const float length = std::sqrt((*axis)[0] * (*axis)[0] + (*axis)[1] * (*axis)[1] + (*axis)[2] * (*axis)[2]);
  if (!(length > 1e-6f)) return Error{field + ".axis: must not be zero"};
  m.axis = {(*axis)[0] / length, (*axis)[1] / length, (*axis)[2] / length};
  if (part.contains("pivot")) {
    auto pivot = vector3(part["pivot"], field + ".pivot");
    if (!pivot) return pivot.take_error();
    m.pivot_m = *pivot;
    spec.has_pivot = true;
  }
  auto offset = angle(part, "offset", field), gain = angle(part, "gain", field);
  auto min = angle(part, "min", field), max = angle(part, "max", field);
  for (auto* r : {&offset, &gain, &min, &max})
    if (!*r) return r->take_error();
  m.offset = offset->value_or(0.f);
  m.gain = gain->value_or(1.f);
  if (min->has_value() != max->has_value()) return Error{field + ": give both min and max, or neither"};
  if (min->has_value()) {
    m.limited = true;
    m.min = **min;
    m.max = **max;
    if (!(m.min <= m.max)) return Error{field + ": min is above max"};
  }
  return spec;
}

}  // namespace

Result<PartMap> parse_part_map(const std::string& json_text, const std::string& name) {
  const json root = json::parse(json_text, nullptr, false);
  if (root.is_discarded()) return Error{"parts map " + name + " is not valid JSON"};
  if (!root.is_object()) return Error{"parts map " + name + ": expected a JSON object"};
  PartMap map;
  if (root.contains("axes")) {
    const json& axes = root["axes"];
    if (!axes.is_object()) return Error{"parts map " + name + ": axes: expected an object"};
    for (const char* key : {"forward", "up"})
      if (axes.contains(key) && !axes[key].is_string())
        return Error{"parts map " + name + ": axes." + key + ": expected a string such as \"+z\""};
    map.axes.forward = axes.value("forward", map.axes.forward);
    map.axes.up = axes.value("up", map.axes.up);
  }
  if (root.contains("scale")) {
    if (!root["scale"].is_number() || !(root["scale"].get<double>() > 0))
      return Error{"parts map " + name + ": scale: expected a positive number"};
    map.axes.scale_to_m = root["scale"].get<double>();
  }
  if (!root.contains("parts") || !root["parts"].is_object())
    return Error{"parts map " + name + ": parts: expected an object of node names"};
  for (const auto& [node, part] : root["parts"].items()) {
    auto spec = part_of(part, "parts." + node);
    if (!spec) return Error{"parts map " + name + ": " + spec.error()};
    map.parts[node] = *spec;
  }
  return map;
}

Result<PartMap> read_part_map(const std::string& path) {
  auto text = formats::read_text_file(path, formats::kMaxManifestBytes, "parts map " + path);
  if (!text) return text.take_error();
  return parse_part_map(*text, path);
}

Status apply_part_map(const PartMap& map, SourceModel& model, const std::string& model_name) {
  const auto world = world_matrices(model);
  for (const auto& [name, spec] : map.parts) {
    std::vector<std::size_t> found;
    for (std::size_t n = 0; n < model.nodes.size(); ++n)
      if (model.nodes[n].name == name) found.push_back(n);
    if (found.size() != 1) {
      std::string names;
      for (const auto& node : model.nodes)
        if (node.name != kSourceAxesNodeName && names.size() < 300) names += (names.empty() ? "" : ", ") + node.name;
      return Error{"model " + model_name + (found.empty() ? " has no node '" : " has several nodes '") + name +
                   "' that the parts map names (its nodes: " + names + ")"};
    }
    SourceNode& node = model.nodes[found[0]];
    const Matrix4 to_node = inverse_affine(world[found[0]]);
    formats::PartMotion motion = spec.motion;
    const auto pivot = spec.has_pivot ? transform_point(to_node, {motion.pivot_m[0], motion.pivot_m[1], motion.pivot_m[2]})
                                      : std::array<double, 3>{0, 0, 0};
    auto axis = transform_direction(to_node, {motion.axis[0], motion.axis[1], motion.axis[2]});
    const double length = std::hypot(axis[0], axis[1], axis[2]);
    motion.pivot_m = {static_cast<float>(pivot[0]), static_cast<float>(pivot[1]), static_cast<float>(pivot[2])};
    motion.axis = {static_cast<float>(axis[0] / length), static_cast<float>(axis[1] / length),
                   static_cast<float>(axis[2] / length)};
    // A translation is given in metres of the model frame; in a node frame scaled by s a model
    // metre is 1 / s node units, which is the length the unit axis took on above.
    if (motion.kind == formats::MotionKind::kTranslation) {
      const auto f = static_cast<float>(length);
      motion.offset *= f, motion.gain *= f, motion.min *= f, motion.max *= f;
    }
    node.motion = motion;
  }
  return Ok{};
}

}  // namespace fvss::pipeline
