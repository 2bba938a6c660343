// The Kitty Hawk's fuselage, cowling, cabin interior, canopy and gull-wing door.
#include <cmath>

#include "pipeline/model/kitty_hawk_parts.h"
#include "pipeline/model/shape_builder.h"

namespace fvss::pipeline::kitty_hawk {

namespace {

// Key stations of the fuselage from the cowling's front to the tail cone: x, half-width,
// half-height, centre height, superellipse exponent (rounder at the ends, boxier at the cabin).
struct Station {
  float x, a, b, cz, n;
};
constexpr Station kFuselage[] = {
    {2.62f, 0.30f, 0.30f, 0.05f, 2.0f},  {2.35f, 0.46f, 0.45f, 0.05f, 2.3f}, {1.85f, 0.57f, 0.57f, 0.05f, 2.6f},
    {1.20f, 0.62f, 0.62f, 0.06f, 2.8f},  {0.40f, 0.64f, 0.64f, 0.06f, 3.0f}, {-0.60f, 0.62f, 0.62f, 0.05f, 3.0f},
    {-1.50f, 0.52f, 0.52f, 0.08f, 2.8f}, {-2.60f, 0.36f, 0.40f, 0.15f, 2.5f}, {-3.80f, 0.20f, 0.26f, 0.25f, 2.2f},
    {-4.75f, 0.07f, 0.10f, 0.32f, 2.0f},
};
constexpr float kCowlingEndX_m = 1.85f;
constexpr int kAround = 40;
constexpr int kPerSpan = 3;  // stations between key stations

// Catmull-Rom through the key stations, so the skin bends smoothly.
Station interpolate(float t) {
  const int count = static_cast<int>(std::size(kFuselage));
  const int i = std::min(static_cast<int>(t), count - 2);
  const float u = t - i;
  auto key = [&](int k) { return kFuselage[std::clamp(k, 0, count - 1)]; };
  auto spline = [&](float p0, float p1, float p2, float p3) {
    return 0.5f * (2 * p1 + (-p0 + p2) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u * u + (-p0 + 3 * p1 - 3 * p2 + p3) * u * u * u);
  };
  const Station a = key(i - 1), b = key(i), c = key(i + 1), d = key(i + 2);
  return {spline(a.x, b.x, c.x, d.x), spline(a.a, b.a, c.a, d.a), spline(a.b, b.b, c.b, d.b),
          spline(a.cz, b.cz, c.cz, d.cz), spline(a.n, b.n, c.n, d.n)};
}

// Canopy stations: x, half-width, half-height about a centre at z = 0.55.
constexpr float kCanopyCentreZ_m = 0.55f;
constexpr Station kCanopy[] = {
    {1.35f, 0.12f, 0.09f, kCanopyCentreZ_m, 2.2f}, {1.10f, 0.45f, 0.32f, kCanopyCentreZ_m, 2.2f},
    {0.85f, 0.56f, 0.43f, kCanopyCentreZ_m, 2.2f}, {0.15f, 0.60f, 0.50f, kCanopyCentreZ_m, 2.2f},
    {-0.55f, 0.56f, 0.46f, kCanopyCentreZ_m, 2.2f}, {-1.05f, 0.32f, 0.26f, kCanopyCentreZ_m, 2.2f},
    {-1.40f, 0.08f, 0.06f, kCanopyCentreZ_m, 2.2f},
};
constexpr float kGlassThickness_m = 0.012f;

// A thin shell over the arc t0..t1 of a station's superellipse: outer arc out, inner arc back.
std::vector<Vec3f> shell(const Station& s, float t0, float t1, float thickness, int points) {
  std::vector<Vec3f> loop;
  auto point = [&](float t, float inset) {
    const float c = std::cos(t), sn = std::sin(t);
    return Vec3f{s.x, (s.a - inset) * std::copysign(std::pow(std::abs(c), 2 / s.n), c),
                 s.cz + (s.b - inset) * std::copysign(std::pow(std::abs(sn), 2 / s.n), sn)};
  };
  for (int k = 0; k <= points; ++k) loop.push_back(point(t0 + (t1 - t0) * k / points, 0));
  for (int k = points; k >= 0; --k) loop.push_back(point(t0 + (t1 - t0) * k / points, thickness));
  return loop;
}

SourceMesh canopy_piece(std::size_t first, std::size_t last, float t0, float t1, float thickness, int points) {
  SourceMesh mesh;
  mesh.material = kGlass;
  std::vector<std::vector<Vec3f>> rings;
  for (std::size_t i = first; i <= last; ++i) rings.push_back(shell(kCanopy[i], t0, t1, thickness, points));
  shapes::skin(mesh, rings, shapes::Cap::kPairedStrip);
  return mesh;
}

}  // namespace

std::vector<SourceMesh> airframe_meshes() {
  SourceMesh cowling, fuselage, interior;
  cowling.material = kPaintRed;
  fuselage.material = kPaintWhite;
  interior.material = kInterior;
  std::vector<shapes::Section> front, rear;
  const int spans = static_cast<int>(std::size(kFuselage)) - 1;
  for (int k = 0; k <= spans * kPerSpan; ++k) {
    const Station s = interpolate(static_cast<float>(k) / kPerSpan);
    const shapes::Section section{s.x, shapes::superellipse(0, s.cz, s.a, s.b, s.n, kAround)};
    if (s.x >= kCowlingEndX_m - 1e-4f) front.push_back(section);
    if (s.x <= kCowlingEndX_m + 1e-4f) rear.push_back(section);
  }
  shapes::loft(cowling, front, false);
  shapes::loft(fuselage, rear, true);
  // The cowling's open front is closed by the spinner's back plate (propeller part).
  // Cabin interior for the cockpit view: instrument panel, glare shield, two front seats.
  shapes::box(interior, {1.00f, -0.55f, 0.20f}, {1.12f, 0.55f, 0.62f});
  shapes::box(interior, {0.95f, -0.50f, 0.62f}, {1.20f, 0.50f, 0.66f});
  for (float y : {-0.30f, 0.30f}) {
    shapes::box(interior, {-0.35f, y - 0.22f, -0.25f}, {0.15f, y + 0.22f, -0.10f});
    shapes::box(interior, {-0.45f, y - 0.22f, -0.25f}, {-0.32f, y + 0.22f, 0.45f});
  }
  std::vector<SourceMesh> meshes;
  meshes.push_back(std::move(fuselage));
  meshes.push_back(std::move(cowling));
  meshes.push_back(std::move(interior));
  return meshes;
}

void add_canopy_and_door(SourceModel& model, std::uint32_t parent) {
  constexpr float kPi = std::numbers::pi_v<float>;
  constexpr int kArcPoints = 12;
  // Fixed glass: the windscreen (stations 0..2), the rear window (4..6) and the right half of
  // the cabin (2..4); the door is the cabin's left half, hinged along the top (gull wing).
  std::vector<SourceMesh> glass;
  glass.push_back(canopy_piece(0, 2, 0.02f, kPi - 0.02f, kGlassThickness_m, 2 * kArcPoints));
  glass.push_back(canopy_piece(4, 6, 0.02f, kPi - 0.02f, kGlassThickness_m, 2 * kArcPoints));
  glass.push_back(canopy_piece(2, 4, kPi / 2, kPi - 0.02f, kGlassThickness_m, kArcPoints));
  add_part(model, "canopy", static_cast<std::int32_t>(parent), std::move(glass), {});

  std::vector<SourceMesh> door;
  door.push_back(canopy_piece(2, 4, 0.12f, kPi / 2, kGlassThickness_m, kArcPoints));
  SourceMesh frame = canopy_piece(2, 4, 0.02f, 0.12f, 0.03f, 2);
  frame.material = kPaintWhite;
  door.push_back(std::move(frame));
  const Vec3f hinge_rear{kCanopy[4].x, 0, kCanopyCentreZ_m + kCanopy[4].b};
  const Vec3f hinge_front{kCanopy[2].x, 0, kCanopyCentreZ_m + kCanopy[2].b};
  // Opens 0 .. 1 to 70 degrees up (positive about +x lifts the left side).
  add_part(model, "door", static_cast<std::int32_t>(parent), std::move(door),
           hinge_motion(formats::PartChannel::kDoor, 0, hinge_rear, hinge_front, 0, 70 * kDeg, 0, 70 * kDeg));
}

}  // namespace fvss::pipeline::kitty_hawk
