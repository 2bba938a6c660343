// Vector features the terrain is to conform to: airfields (runways, taxiways, aprons) and water
// (lakes, rivers, shores), in the database frame's metres. pipeline/ingest/feature_reader.h
// reads them from any vector format OGR reads (GeoJSON, Shapefile, GeoPackage); feature_surface.h
// gives the height each asks of the terrain, feature_field.h lays them all into the build's
// posts and feature_graph.h puts their outlines on the vertex lattice, where the finest tiles
// make them exact mesh edges (fvss-db build --features FILE [--features-crs CRS]).
//
// The feature's class is its `fvss_class` property; the other properties by class:
//   runway   polygon. `elevation_m`: level at it. Or `profile`: points "lon lat elevation_m"
//            (in the file's CRS, metres above sea level) along the centreline, a GeoJSON array
//            [[x, y, z], ...] or the same numbers as text: flat across its width, linear along
//            its axis between them (a surveyed longitudinal profile; ZYTX's thresholds).
//            Neither: level at the terrain's mean under it (decided when it is built).
//   taxiway, apron   polygon, flat; `elevation_m` optional, as for a runway.
//   water    polygon, flat at `elevation_m` or at its shore's lowest level.
//   river    a line with `width_m`, or a polygon.
//   shore    a line (a coastline).
// `name` (or the feature's id) names it in messages.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "formats/geo_frame.h"

namespace fvss::pipeline {

enum class FeatureClass { kRunway, kTaxiway, kApron, kWater, kRiver, kShore };

inline const char* feature_class_name(FeatureClass c) {
  switch (c) {
    case FeatureClass::kRunway: return "runway";
    case FeatureClass::kTaxiway: return "taxiway";
    case FeatureClass::kApron: return "apron";
    case FeatureClass::kWater: return "water";
    case FeatureClass::kRiver: return "river";
    case FeatureClass::kShore: return "shore";
  }
  return "?";
}

// A closed ring, its first point not repeated at the end: an outer ring counter-clockwise, a
// hole clockwise (the reader orients them so).
using Ring = std::vector<formats::FramePoint>;

// A point of a runway's longitudinal profile, in the frame.
struct ProfilePoint {
  formats::FramePoint at;
  double elevation_m = 0;
};

struct Feature {
  FeatureClass kind = FeatureClass::kRunway;
  std::string name;
  std::vector<Ring> polygon;               // the outer ring, then its holes (a river line's: its width's outline)
  std::vector<formats::FramePoint> line;   // rivers and shores given as lines
  std::optional<double> elevation_m;       // level at this height above sea level
  std::vector<ProfilePoint> profile;       // a runway's surveyed profile (two points or more)
  std::optional<double> width_m;           // a river line's width
};

struct FeatureSet {
  std::string source;  // the file, for messages
  std::vector<Feature> features;
};

}  // namespace fvss::pipeline
