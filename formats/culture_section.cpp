#include "formats/culture_section.h"

#include <zstd.h>

#include <cassert>
#include <cmath>
#include <string_view>

#include "formats/byte_io.h"
#include "formats/path_safety.h"

namespace fvss::formats {

namespace {

constexpr std::uint8_t kStored = 0;
constexpr std::uint8_t kZstd = 1;
constexpr int kZstdLevel = 9;
// Instances are stored column by column (all model indices, then all x, ...): neighbouring
// values of one column are alike, which is what zstd finds.
constexpr std::size_t kInstanceBytes = 2 + 7 * 4;
constexpr std::string_view kModelsFolder = "models/";

bool finite_all(const std::array<float, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

std::vector<std::uint8_t> pack_instances(const std::vector<CultureInstance>& instances) {
  ByteWriter out;
  for (const auto& i : instances) out.u16(i.model);
  for (int axis = 0; axis < 3; ++axis)
    for (const auto& i : instances) out.f32(i.position_m[axis]);
  for (const auto& i : instances) out.f32(i.heading_rad);
  for (int axis = 0; axis < 3; ++axis)
    for (const auto& i : instances) out.f32(i.scale[axis]);
  return out.take();
}

std::vector<CultureInstance> unpack_instances(std::span<const std::uint8_t> raw, std::size_t count) {
  ByteReader in(raw);
  std::vector<CultureInstance> instances(count);
  for (auto& i : instances) i.model = in.u16();
  for (int axis = 0; axis < 3; ++axis)
    for (auto& i : instances) i.position_m[axis] = in.f32();
  for (auto& i : instances) i.heading_rad = in.f32();
  for (int axis = 0; axis < 3; ++axis)
    for (auto& i : instances) i.scale[axis] = in.f32();
  assert(in.ok());
  return instances;
}

}  // namespace

Status check_tile_culture(const TileCulture& culture) {
  if (culture.models.empty() || culture.models.size() > kMaxCultureModels)
    return Error{"culture names " + std::to_string(culture.models.size()) + " models (1.." +
                 std::to_string(kMaxCultureModels) + " allowed)"};
  if (culture.instances.size() > kMaxCultureInstances)
    return Error{"culture holds " + std::to_string(culture.instances.size()) + " instances (at most " +
                 std::to_string(kMaxCultureInstances) + ")"};
  for (const auto& model : culture.models) {
    if (Status status = check_reference_path(model.path); !status) return status;
    if (!model.path.starts_with(kModelsFolder))
      return Error{"culture model '" + model.path + "' is not under models/"};
    if (model.kind != CultureKind::kBuilding && model.kind != CultureKind::kTree)
      return Error{"culture model '" + model.path + "' has unknown kind " + std::to_string(static_cast<int>(model.kind))};
    if (!(std::isfinite(model.visibility_range_m) && model.visibility_range_m > 0))
      return Error{"culture model '" + model.path + "' visibility range is not positive and finite"};
  }
  for (std::size_t n = 0; n < culture.instances.size(); ++n) {
    const CultureInstance& i = culture.instances[n];
    if (i.model >= culture.models.size())
      return Error{"culture instance " + std::to_string(n) + " names model " + std::to_string(i.model) + " of " +
                   std::to_string(culture.models.size())};
    if (!finite_all(i.position_m) || !std::isfinite(i.heading_rad) || !finite_all(i.scale))
      return Error{"culture instance " + std::to_string(n) + " is not finite"};
    if (!(i.scale[0] > 0 && i.scale[1] > 0 && i.scale[2] > 0))
      return Error{"culture instance " + std::to_string(n) + " has a scale that is not positive"};
  }
  return Ok{};
}

TileSection encode_culture_section(const TileCulture& culture) {
  assert(check_tile_culture(culture).ok());
  const std::vector<std::uint8_t> raw = pack_instances(culture.instances);
  std::vector<std::uint8_t> packed(ZSTD_compressBound(raw.size()));
  const std::size_t packed_size = ZSTD_compress(packed.data(), packed.size(), raw.data(), raw.size(), kZstdLevel);
  const bool use_zstd = !ZSTD_isError(packed_size) && packed_size < raw.size();

  ByteWriter out;
  out.u16(kCultureSectionVersion);
  out.u16(static_cast<std::uint16_t>(culture.models.size()));
  out.u32(static_cast<std::uint32_t>(culture.instances.size()));
  out.u8(use_zstd ? kZstd : kStored);
  out.zeros(3);
  for (const auto& model : culture.models) {
    out.u16(static_cast<std::uint16_t>(model.path.size()));
    out.bytes(std::span(reinterpret_cast<const std::uint8_t*>(model.path.data()), model.path.size()));
    out.u8(static_cast<std::uint8_t>(model.kind));
    out.f32(model.visibility_range_m);
  }
  if (use_zstd)
    out.bytes(std::span<const std::uint8_t>(packed).first(packed_size));
  else
    out.bytes(raw);
  return {kSectionCulture, out.take()};
}

Result<TileCulture> decode_culture_section(std::span<const std::uint8_t> bytes) {
  ByteReader in(bytes);
  const std::uint16_t version = in.u16();
  const std::uint16_t model_count = in.u16();
  const std::uint32_t instance_count = in.u32();
  const std::uint8_t compression = in.u8();
  const auto reserved = in.bytes(3);
  if (!in.ok()) return Error{"culture section: " + in.error()};
  if (version != kCultureSectionVersion)
    return Error{"unsupported culture section version " + std::to_string(version) + " (this build reads " +
                 std::to_string(kCultureSectionVersion) + ")"};
  if (reserved[0] != 0 || reserved[1] != 0 || reserved[2] != 0)
    return Error{"culture section reserved bytes are not zero"};
  if (compression != kStored && compression != kZstd)
    return Error{"culture section compression " + std::to_string(compression) + " is unknown"};
  if (model_count == 0 || model_count > kMaxCultureModels || instance_count > kMaxCultureInstances)
    return Error{"culture section counts (" + std::to_string(model_count) + " models, " +
                 std::to_string(instance_count) + " instances) are out of range"};
  TileCulture culture;
  for (int m = 0; m < model_count; ++m) {
    CultureModelRef model;
    const auto path = in.bytes(in.u16());
    model.path.assign(path.begin(), path.end());
    model.kind = static_cast<CultureKind>(in.u8());
    model.visibility_range_m = in.f32();
    if (!in.ok()) return Error{"culture section: " + in.error()};
    culture.models.push_back(std::move(model));
  }
  const std::size_t raw_size = std::size_t{instance_count} * kInstanceBytes;
  const auto payload = in.bytes(in.remaining());
  std::vector<std::uint8_t> raw;
  if (compression == kStored) {
    if (payload.size() != raw_size)
      return Error{"culture section holds " + std::to_string(payload.size()) + " instance bytes, " +
                   std::to_string(instance_count) + " instances need " + std::to_string(raw_size)};
    raw.assign(payload.begin(), payload.end());
  } else {
    // zstd states its content size; a frame that does not state exactly ours is rejected before
    // anything of the claimed size is allocated.
    const unsigned long long content = ZSTD_getFrameContentSize(payload.data(), payload.size());
    if (content != raw_size)
      return Error{"culture section's zstd frame does not hold the " + std::to_string(raw_size) + " bytes of " +
                   std::to_string(instance_count) + " instances"};
    raw.resize(raw_size);
    const std::size_t size = ZSTD_decompress(raw.data(), raw.size(), payload.data(), payload.size());
    if (ZSTD_isError(size) || size != raw.size())
      return Error{"culture section does not decompress to its " + std::to_string(raw_size) + " bytes"};
  }
  culture.instances = unpack_instances(raw, instance_count);
  if (Status status = check_tile_culture(culture); !status) return status.take_error();
  return culture;
}

std::size_t culture_section_instance_count(std::span<const std::uint8_t> bytes) {
  ByteReader in(bytes);
  const std::uint16_t version = in.u16();
  in.u16();
  const std::uint32_t count = in.u32();
  return in.ok() && version == kCultureSectionVersion && count <= kMaxCultureInstances ? count : 0;
}

}  // namespace fvss::formats
