// Procedural culture, when no vector file is given: buildings and trees placed per tile,
// deterministically, by rules a demanding user can read and tune:
//  - candidates on a global jittered lattice anchored at the frame's origin (buildings every
//    30 m, trees every 25 m), so a tile's culture depends only on where it is, never on the
//    tiling, and neighbouring tiles never double a candidate (each belongs to the tile its
//    point falls in);
//  - buildings where the ground is below 12 degrees of slope and above the sea, densest at the
//    named city centre (a Gaussian of the city radius) plus sparse villages (value-noise
//    clusters); towers in the core, apartment blocks in the city, houses and warehouses around;
//    aligned to the city's street grid;
//  - trees below the tree line, where the slope is under 35 degrees, in forest patches
//    (value noise) and scattered elsewhere, thinned where buildings are dense; broadleaf below
//    1200 m, conifers above.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "formats/culture_section.h"
#include "pipeline/culture/culture_models.h"
#include "pipeline/surface/elevation_surface.h"
#include "pipeline/surface/grid_height.h"
#include "pipeline/texture/terrain_texture.h"

namespace fvss::pipeline {

// The ground under a point of the frame (metres above sea level): the build passes the tile
// mesh's exact height so culture stands on the drawn surface.
using GroundHeight = std::function<double(double x_m, double y_m)>;

struct CityCentre {
  std::string name;
  double x_m = 0;  // in the database frame
  double y_m = 0;
};

struct CultureRules {
  std::optional<CityCentre> city;
  double city_radius_m = 7000;
  double city_buildings_per_km2 = 500;   // at the centre
  double village_buildings_per_km2 = 60;  // inside a village cluster
  double forest_trees_per_km2 = 700;
  double scattered_trees_per_km2 = 40;
  double max_building_slope_deg = 12;
  double max_tree_slope_deg = 35;
  double tree_line_m = 2800;
  double visibility_scale = 1;  // multiplies every model's visibility range
};

// Buildings per km2 the rules place around a point (the city's Gaussian plus the villages): the
// texture baker shades the same ground as built-up, so town and villages seen from afar match
// the buildings seen close.
double building_density_per_km2(const CultureRules& rules, double x_m, double y_m);

// Visibility range of a model's instances (before visibility_scale): what a pilot still
// resolves of it (towers from 12 km, trees from 2.5 km).
float culture_visibility_m(CultureModelId id);

// The tile's instances in frame coordinates (z the ground height), sorted as placed.
struct PlacedInstance {
  CultureModelId model;
  double x_m, y_m, z_m;
  float heading_rad;
  std::array<float, 3> scale;
};

std::vector<PlacedInstance> place_procedural_culture(const HeightGrid& heights, const TileFootprint& tile,
                                                     const CultureRules& rules, const GroundHeight& ground);

// Instances -> the tile's CULT contents (models referenced by path, positions tile-local);
// nullopt when there are none.
std::optional<formats::TileCulture> tile_culture(const std::vector<PlacedInstance>& instances,
                                                 const TileFootprint& tile, const CultureRules& rules);

// The slope (degrees) of the grid's bilinear surface at a point.
double slope_deg(const HeightGrid& heights, double x_m, double y_m);

}  // namespace fvss::pipeline
