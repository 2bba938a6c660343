// The weather's haze as an optical depth: the configured visibility is the meteorological
// visibility at the ground (Koschmieder: contrast falls to 2 %, exp(-3.912), at that distance),
// and the aerosol thins with height above the ground with a scale height, so the view down from
// 3000 m crosses far less haze than the same distance along the ground.
//
// Extinction at height h: beta(h) = beta_ground * exp(-(h - ground_m) / scale_height_m). Along a
// straight line between heights a and b, the optical depth is the distance times the mean of
// beta over [a, b] (beta depends on height only), in closed form. The terrain's shader
// evaluates the same law per fragment (runtime/terrain/terrain_shading.cpp); fixed-function fog
// (culture, models) uses the extinction a line from the eye to the ground sees.
#pragma once

namespace fvss::scene {

// ln(1 / 0.02): the contrast threshold of meteorological visibility (Koschmieder 1924; WMO
// Guide to Instruments and Methods of Observation, No. 8, "meteorological optical range" uses 5 %,
// the classic visual range 2 %).
inline constexpr double kKoschmiederOpticalDepth = 3.912023005428146;
// Aerosol (Mie) scale height of the boundary layer: 1.2 km (Bruneton and Neyret, "Precomputed
// Atmospheric Scattering", EGSR 2008, H_M = 1.2 km).
inline constexpr double kHazeScaleHeightM = 1200;

// The uniform the scene's root carries for the terrain's shader: vec4 (beta_ground_per_m,
// ground_m, scale_height_m, eye height m), updated each frame.
inline constexpr const char* kHazeUniform = "fvss_haze";

struct Haze {
  double beta_ground_per_m = kKoschmiederOpticalDepth / 30000;
  double ground_m = 0;  // height where the visibility holds
  double scale_height_m = kHazeScaleHeightM;

  static Haze from_visibility(double visibility_m, double ground_m);
  // Mean extinction on a straight line between heights a and b (either order).
  double mean_extinction_per_m(double a_m, double b_m) const;
  double optical_depth(double distance_m, double a_m, double b_m) const {
    return distance_m * mean_extinction_per_m(a_m, b_m);
  }
  // The distance at which a line from the eye to the ground reaches the visibility's threshold:
  // beyond it the ground is lost in the haze (the far plane of the terrain).
  double ground_visual_range_m(double eye_m) const;
};

}  // namespace fvss::scene
