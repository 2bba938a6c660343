#include "pipeline/culture/vector_culture.h"

#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "pipeline/ingest/gdal_session.h"

namespace fvss::pipeline {

namespace {

constexpr double kStorey_m = 3;
constexpr double kDefaultBuildingHeight_m = 8;

struct Footprint {
  double cx, cy, length, width, heading;
};

// The minimum-area rectangle enclosing the ring: one of its sides lies along an edge of the
// convex hull, so trying every edge direction of the ring finds it.
Footprint minimum_rectangle(const std::vector<std::array<double, 2>>& ring) {
  Footprint best{0, 0, 0, 0, 0};
  double best_area = -1;
  for (std::size_t e = 0; e + 1 < ring.size(); ++e) {
    const double dx = ring[e + 1][0] - ring[e][0], dy = ring[e + 1][1] - ring[e][1];
    const double length = std::hypot(dx, dy);
    if (length < 1e-9) continue;
    const double ux = dx / length, uy = dy / length;
    double lo_u = 1e300, hi_u = -1e300, lo_v = 1e300, hi_v = -1e300;
    for (const auto& p : ring) {
      const double u = p[0] * ux + p[1] * uy, v = -p[0] * uy + p[1] * ux;
      lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u), lo_v = std::min(lo_v, v), hi_v = std::max(hi_v, v);
    }
    const double area = (hi_u - lo_u) * (hi_v - lo_v);
    if (best_area >= 0 && area >= best_area) continue;
    best_area = area;
    const double cu = (lo_u + hi_u) / 2, cv = (lo_v + hi_v) / 2;
    best = {cu * ux - cv * uy, cu * uy + cv * ux, hi_u - lo_u, hi_v - lo_v, std::atan2(uy, ux)};
  }
  if (best.width > best.length) {  // x of the model runs along the long side
    std::swap(best.width, best.length);
    best.heading += std::numbers::pi / 2;
  }
  return best;
}

std::string field(OGRFeature& feature, const char* name) {
  const int index = feature.GetFieldIndex(name);
  return index >= 0 && feature.IsFieldSetAndNotNull(index) ? feature.GetFieldAsString(index) : "";
}

double building_height(OGRFeature& feature) {
  if (const std::string h = field(feature, "height"); !h.empty() && std::atof(h.c_str()) > 0) return std::atof(h.c_str());
  for (const char* levels : {"levels", "building:levels"})
    if (const std::string l = field(feature, levels); !l.empty() && std::atof(l.c_str()) > 0)
      return std::atof(l.c_str()) * kStorey_m;
  return kDefaultBuildingHeight_m;
}

CultureModelId building_model(const std::string& type, double height_m, double length_m) {
  if (type == "house") return CultureModelId::kHouse;
  if (type == "apartment") return CultureModelId::kApartmentBlock;
  if (type == "tower") return CultureModelId::kTower;
  if (type == "warehouse") return CultureModelId::kWarehouse;
  if (height_m > 36) return CultureModelId::kTower;
  if (height_m > 12) return CultureModelId::kApartmentBlock;
  return length_m > 30 ? CultureModelId::kWarehouse : CultureModelId::kHouse;
}

VectorFeature building_feature(const Footprint& f, const std::string& type, double height_m) {
  const CultureModelId model = building_model(type, height_m, f.length);
  const CultureModelInfo& info = culture_model_info(model);
  const auto sx = static_cast<float>(std::max(f.length, 2.0) / info.length_m);
  const auto sy = static_cast<float>(std::max(f.width, 2.0) / info.width_m);
  return {model, f.cx, f.cy, static_cast<float>(f.heading), {sx, sy, static_cast<float>(height_m / info.height_m)},
          f.length / 2, f.width / 2};
}

VectorFeature point_feature(double x, double y, OGRFeature& feature) {
  const std::string kind = field(feature, "kind"), type = field(feature, "type");
  if (kind == "building" || type == "house" || type == "apartment" || type == "tower" || type == "warehouse") {
    const double h = building_height(feature);
    const CultureModelInfo& info = culture_model_info(building_model(type, h, 10));
    return building_feature({x, y, info.length_m, info.width_m, 0}, type, h);
  }
  const CultureModelId model = type == "conifer" ? CultureModelId::kConiferTree : CultureModelId::kBroadleafTree;
  const std::string h = field(feature, "height");
  const float s = h.empty() ? 1.f : static_cast<float>(std::atof(h.c_str()) / culture_model_info(model).height_m);
  return {model, x, y, 0.f, {s, s, s}, 0, 0};
}

bool valid_geographic(const OGREnvelope& e) {
  return e.MinX >= -180.0001 && e.MaxX <= 180.0001 && e.MinY >= -90.0001 && e.MaxY <= 90.0001;
}

}  // namespace

Result<VectorCulture> read_vector_culture(const std::string& path, const std::string& crs_override,
                                          const formats::Frame& frame, const FrameExtent& database) {
  ensure_gdal_ready();
  std::unique_ptr<GDALDataset> dataset(
      GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
  if (!dataset) return Error{"culture file " + path + " is not a vector file OGR can read"};
  OGRSpatialReference frame_srs;
  if (frame_srs.importFromProj4(frame.proj_definition.c_str()) != OGRERR_NONE)
    return Error{"the database frame '" + frame.proj_definition + "' is not a valid PROJ definition"};
  OGRSpatialReference given;
  if (!crs_override.empty() && given.SetFromUserInput(crs_override.c_str()) != OGRERR_NONE)
    return Error{"--culture-crs '" + crs_override + "' is not a CRS GDAL understands"};
  given.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  VectorCulture culture;
  for (OGRLayer* layer : dataset->GetLayers()) {
    const OGRSpatialReference* declared = layer->GetSpatialRef();
    if (crs_override.empty() && !declared)
      return Error{"culture file " + path + " layer '" + layer->GetName() +
                   "' declares no CRS (give it one with --culture-crs, e.g. EPSG:4326)"};
    OGRSpatialReference source = crs_override.empty() ? *declared : given;
    source.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    OGREnvelope extent;
    if (source.IsGeographic() && layer->GetExtent(&extent, TRUE) == OGRERR_NONE && !valid_geographic(extent))
      return Error{"culture file " + path + " has coordinates beyond longitude/latitude although its CRS is geographic: "
                   "it is in another CRS that it does not declare (give it with --culture-crs)"};
    std::unique_ptr<OGRCoordinateTransformation> to_frame(OGRCreateCoordinateTransformation(&source, &frame_srs));
    if (!to_frame) return Error{"culture file " + path + ": its CRS cannot be transformed to the database frame"};
    layer->ResetReading();
    while (std::unique_ptr<OGRFeature> feature{layer->GetNextFeature()}) {
      OGRGeometry* geometry = feature->GetGeometryRef();
      if (!geometry || geometry->transform(to_frame.get()) != OGRERR_NONE) continue;
      std::vector<VectorFeature> made;
      const auto flat = wkbFlatten(geometry->getGeometryType());
      if (flat == wkbPoint) {
        const auto* p = geometry->toPoint();
        made.push_back(point_feature(p->getX(), p->getY(), *feature));
      } else if (flat == wkbPolygon || flat == wkbMultiPolygon) {
        std::vector<const OGRPolygon*> polygons;
        if (flat == wkbPolygon) polygons.push_back(geometry->toPolygon());
        else
          for (const OGRPolygon* p : *geometry->toMultiPolygon()) polygons.push_back(p);
        for (const OGRPolygon* polygon : polygons) {
          const OGRLinearRing* ring = polygon->getExteriorRing();
          if (!ring || ring->getNumPoints() < 4) continue;
          std::vector<std::array<double, 2>> points;
          for (int k = 0; k < ring->getNumPoints(); ++k) points.push_back({ring->getX(k), ring->getY(k)});
          made.push_back(building_feature(minimum_rectangle(points), field(*feature, "type"), building_height(*feature)));
        }
      }
      for (const VectorFeature& f : made) {
        if (f.x_m < database.min_x_m || f.x_m > database.max_x_m || f.y_m < database.min_y_m || f.y_m > database.max_y_m)
          ++culture.outside;
        else
          culture.features.push_back(f);
      }
    }
  }
  if (culture.features.empty())
    return Error{"culture file " + path + " has no point or polygon inside the database (" +
                 std::to_string(culture.outside) + " outside it)"};
  // Sorted by x (then y, for determinism), so a tile finds its features by binary search.
  std::sort(culture.features.begin(), culture.features.end(), [](const VectorFeature& a, const VectorFeature& b) {
    return a.x_m < b.x_m || (a.x_m == b.x_m && a.y_m < b.y_m);
  });
  return culture;
}

std::vector<PlacedInstance> vector_instances_in_tile(const VectorCulture& culture, const TileFootprint& tile,
                                                     const GroundHeight& ground) {
  std::vector<PlacedInstance> placed;
  const auto first = std::lower_bound(culture.features.begin(), culture.features.end(), tile.origin_x_m,
                                      [](const VectorFeature& f, double x) { return f.x_m < x; });
  for (auto it = first; it != culture.features.end() && it->x_m < tile.origin_x_m + tile.size_m; ++it) {
    const VectorFeature& f = *it;
    if (f.y_m < tile.origin_y_m || f.y_m >= tile.origin_y_m + tile.size_m) continue;
    double z = ground(f.x_m, f.y_m);
    const double c = std::cos(f.heading_rad), s = std::sin(f.heading_rad);
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0})
        z = std::min(z, ground(f.x_m + c * sx * f.half_length_m - s * sy * f.half_width_m,
                               f.y_m + s * sx * f.half_length_m + c * sy * f.half_width_m));
    placed.push_back({f.model, f.x_m, f.y_m, z, f.heading_rad, f.scale});
  }
  return placed;
}

}  // namespace fvss::pipeline
