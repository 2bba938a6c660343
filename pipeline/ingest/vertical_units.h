// Heights in metres whatever the source says: the unit a band declares (GDAL's unit type:
// USGS DEMs say "ft" or "m", netCDF "meters", most GeoTIFFs nothing) becomes a factor to metres,
// and the values that are voids rather than ground become NaN.
#pragma once

#include <cmath>
#include <string>

#include "formats/result.h"

namespace fvss::pipeline {

// Metres per unit of the declared vertical unit. An empty unit means metres (GeoTIFF, HFA and
// SRTM carry none and are metres by convention); an unknown one is an error, not a guess.
// "ft"/"foot"/"feet" is the international foot (0.3048 m, exact by definition since 1959); the
// US survey foot (1200/3937 m) when named so ("US survey foot", "ftUS", "us-ft").
Result<double> metres_per_vertical_unit(const std::string& unit);

// Elevations a real surface cannot have, so they are voids whether declared or not: SRTM and
// DTED mark voids -32768/-32767, and many products use such sentinels without declaring them.
// The deepest ocean point (Challenger Deep) is about 10,935 m below sea level and the highest
// (Everest) 8,849 m above it (GEBCO 2021; Nepal-China survey 2020): a margin beyond both.
inline constexpr double kLowestGroundM = -12000.0;
inline constexpr double kHighestGroundM = 9500.0;

inline bool plausible_height(double height_m) {
  return std::isfinite(height_m) && height_m >= kLowestGroundM && height_m <= kHighestGroundM;
}

}  // namespace fvss::pipeline
