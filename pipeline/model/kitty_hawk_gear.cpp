// The Kitty Hawk's propeller (spinner and two twisted blades) and its retractable tricycle
// landing gear (legs with their wheels as child nodes).
#include <cmath>

#include "pipeline/model/kitty_hawk_parts.h"
#include "pipeline/model/shape_builder.h"

namespace fvss::pipeline::kitty_hawk {

namespace {

constexpr float kPropellerX_m = 2.74f;        // blade plane
constexpr float kPropellerRadius_m = 0.97f;   // 1.94 m two-blade propeller (IO-540 class)
constexpr float kPropellerPitch_m = 1.9f;     // advance per turn: sets the blade twist
constexpr float kSpinnerTipX_m = 2.99f;  // length 7.74 m to the tail cone, as the LE-500's 7.743 m
constexpr float kSpinnerBaseX_m = 2.62f;
constexpr float kSpinnerRadius_m = 0.30f;

SourceMesh spinner() {
  SourceMesh mesh;
  mesh.material = kPaintRed;
  std::vector<std::array<float, 2>> profile;
  for (int k = 0; k <= 8; ++k) {
    const float f = k / 8.f;
    profile.push_back({kSpinnerTipX_m - f * (kSpinnerTipX_m - kSpinnerBaseX_m), kSpinnerRadius_m * std::sqrt(f)});
  }
  shapes::revolve_x(mesh, profile, 24);
  return mesh;
}

// One blade along +z, chord turned into the disc by its pitch angle atan(P / (2 pi r)), then
// turned about x by `roll` for the other blade.
void blade(SourceMesh& mesh, float roll) {
  const std::size_t first = mesh.vertices.size();
  std::vector<shapes::WingStation> stations;
  for (float r : {0.22f, 0.45f, 0.75f, kPropellerRadius_m}) {
    const float chord = 0.17f - 0.07f * (r / kPropellerRadius_m);
    stations.push_back({{kPropellerX_m + chord / 2, 0, r}, chord});
  }
  shapes::lifting_surface(mesh, stations, 0.12f, 0, 1, true);
  auto turn = [roll](const Vec3f& p, bool is_normal) {
    const float r = std::max(0.1f, std::abs(p[2]));
    const float twist = std::numbers::pi_v<float> / 2 - std::atan(kPropellerPitch_m / (2 * std::numbers::pi_v<float> * r));
    const float cx = is_normal ? 0 : kPropellerX_m;
    const float x = p[0] - cx, y = p[1];
    const Vec3f twisted{cx + x * std::cos(twist) - y * std::sin(twist), x * std::sin(twist) + y * std::cos(twist), p[2]};
    return Vec3f{twisted[0], twisted[1] * std::cos(roll) - twisted[2] * std::sin(roll),
                 twisted[1] * std::sin(roll) + twisted[2] * std::cos(roll)};
  };
  shapes::transform_from(mesh, first, [&](const Vec3f& p) { return turn(p, false); },
                         [&](const Vec3f& n) { return turn(n, true); });
}

// A wheel whose axle runs along y through `centre`: tyre, and hub caps on both sides.
std::vector<SourceMesh> wheel(const Vec3f& centre, float radius, float width) {
  SourceMesh tyre, hub;
  tyre.material = kTyre;
  hub.material = kMetal;
  std::vector<std::vector<Vec3f>> rings;
  // A rounded tyre section swept around the axle: 10 points of a stadium in (radial, axial).
  for (int k = 0; k < 28; ++k) {
    const float a = 2 * std::numbers::pi_v<float> * k / 28;
    std::vector<Vec3f> ring;
    for (int i = 0; i < 10; ++i) {
      const float t = 2 * std::numbers::pi_v<float> * i / 10;
      const float radial = radius - 0.3f * radius * (1 - std::cos(t)) * 0.5f;
      const float axial = 0.5f * width * std::sin(t);
      ring.push_back({centre[0] + radial * std::cos(a), centre[1] + axial, centre[2] + radial * std::sin(a)});
    }
    rings.push_back(std::move(ring));
  }
  rings.push_back(rings.front());
  shapes::skin(tyre, rings, shapes::Cap::kNone);
  for (float side : {-1.f, 1.f})
    shapes::cylinder(hub, {centre[0], centre[1] + side * 0.25f * width, centre[2]},
                     {centre[0], centre[1] + side * 0.52f * width, centre[2]}, 0.55f * radius, 16);
  std::vector<SourceMesh> meshes;
  meshes.push_back(std::move(tyre));
  meshes.push_back(std::move(hub));
  return meshes;
}

SourceMesh strut(const Vec3f& top, const Vec3f& bottom, float radius) {
  SourceMesh mesh;
  mesh.material = kMetal;
  shapes::cylinder(mesh, top, bottom, radius, 12);
  return mesh;
}

}  // namespace

void add_propeller(SourceModel& model, std::uint32_t parent) {
  std::vector<SourceMesh> meshes;
  meshes.push_back(spinner());
  SourceMesh blades;
  blades.material = kBlade;
  blade(blades, 0);
  blade(blades, std::numbers::pi_v<float>);
  meshes.push_back(std::move(blades));
  formats::PartMotion spin;
  spin.channel = formats::PartChannel::kPropeller;
  spin.kind = formats::MotionKind::kRotation;
  spin.pivot_m = {kPropellerX_m, 0, 0};
  spin.axis = {1, 0, 0};  // positive: clockwise seen from the cockpit, as a Lycoming turns
  spin.gain = 1;
  add_part(model, "propeller", static_cast<std::int32_t>(parent), std::move(meshes), spin);
}

void add_landing_gear(SourceModel& model, std::uint32_t parent) {
  const auto p = static_cast<std::int32_t>(parent);
  constexpr float kNoseWheelRadius_m = 0.19f;
  // Nose leg under the engine, folding back (positive about +y) into the nose.
  const Vec3f nose_top{kNoseGearX_m, 0, -0.35f};
  const Vec3f nose_axle{kNoseGearX_m, 0, kGroundZ_m + kNoseWheelRadius_m};
  const std::uint32_t nose = add_part(
      model, "gear_nose", p, strut(nose_top, {nose_axle[0], 0, nose_axle[2] + 0.05f}, 0.04f),
      hinge_motion(formats::PartChannel::kGear, 0, nose_top, {nose_top[0], 1, nose_top[2]}, 90 * kDeg, -90 * kDeg, 0,
                   90 * kDeg));
  add_part(model, "wheel_nose", static_cast<std::int32_t>(nose), wheel(nose_axle, kNoseWheelRadius_m, 0.12f), {});
  // Main legs from the wing's underside, folding inward toward the fuselage.
  for (float side : {1.f, -1.f}) {
    const WingGeometry g = wing_at(side * kMainGearY_m);
    const Vec3f top{kMainGearX_m, side * kMainGearY_m, g.leading_edge[2] - 0.08f};
    const Vec3f axle{kMainGearX_m, side * (kMainGearY_m + 0.12f), kGroundZ_m + kWheelRadius_m};
    const float retracted = -side * 85 * kDeg;  // left: negative about +x moves the wheel to -y
    const bool left = side > 0;
    const std::uint32_t leg = add_part(
        model, left ? "gear_left" : "gear_right", p, strut(top, {axle[0], axle[1] - side * 0.06f, axle[2]}, 0.045f),
        hinge_motion(formats::PartChannel::kGear, left ? 1 : 2, top, {top[0] + 1, top[1], top[2]}, retracted, -retracted,
                     std::min(retracted, 0.f), std::max(retracted, 0.f)));
    add_part(model, left ? "wheel_left" : "wheel_right", static_cast<std::int32_t>(leg),
             wheel(axle, kWheelRadius_m, 0.14f), {});
  }
}

}  // namespace fvss::pipeline::kitty_hawk
