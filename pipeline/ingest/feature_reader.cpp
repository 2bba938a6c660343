#include "pipeline/ingest/feature_reader.h"

#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "pipeline/ingest/crs_transforms.h"
#include "pipeline/ingest/gdal_session.h"
#include "pipeline/ingest/local_frame.h"

namespace fvss::pipeline {

namespace {

constexpr double kLowestElevation = -500, kHighestElevation = 9000;  // m: the Dead Sea shore to above Everest

std::optional<FeatureClass> class_of(const std::string& s) {
  for (FeatureClass c : {FeatureClass::kRunway, FeatureClass::kTaxiway, FeatureClass::kApron, FeatureClass::kWater,
                         FeatureClass::kRiver, FeatureClass::kShore})
    if (s == feature_class_name(c)) return c;
  return std::nullopt;
}

bool wants_polygon(FeatureClass c) { return c != FeatureClass::kShore; }
bool wants_line(FeatureClass c) { return c == FeatureClass::kRiver || c == FeatureClass::kShore; }

// Every number in a property's text, in order: a GeoJSON array [[x, y, z], ...] reads as the
// same numbers as "x y z, x y z".
std::optional<std::vector<double>> numbers_in(const char* text) {
  std::vector<double> out;
  const char* p = text;
  while (*p) {
    if (std::isdigit(static_cast<unsigned char>(*p)) || *p == '-' || *p == '+' || *p == '.') {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      if (end == p || !std::isfinite(v)) return std::nullopt;
      out.push_back(v);
      p = end;
    } else if (*p == '[' || *p == ']' || *p == ',' || *p == ';' || std::isspace(static_cast<unsigned char>(*p))) {
      ++p;
    } else {
      return std::nullopt;
    }
  }
  return out;
}

double signed_area(const Ring& r) {
  double twice = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto& a = r[i];
    const auto& b = r[(i + 1) % r.size()];
    twice += a.x_m * b.y_m - b.x_m * a.y_m;
  }
  return 0.5 * twice;
}

Ring ring_of(const OGRLinearRing& ring) {
  Ring out;
  for (int i = 0; i < ring.getNumPoints(); ++i) out.push_back({ring.getX(i), ring.getY(i)});
  if (out.size() > 1 && out.front().x_m == out.back().x_m && out.front().y_m == out.back().y_m) out.pop_back();
  return out;
}

class Reader {
 public:
  Reader(std::string path, OGRCoordinateTransformation& to_frame) : path_(std::move(path)), to_frame_(to_frame) {}

  Status read(OGRFeature& f, FeatureSet& out) {
    const int name_field = f.GetFieldIndex("name");
    if (name_field >= 0 && f.IsFieldSetAndNotNull(name_field)) {
      name_ = f.GetFieldAsString(name_field);
    } else {
      char id[32];  // "#FID" (snprintf: GCC 12 warns falsely on "#" + std::to_string)
      std::snprintf(id, sizeof id, "#%lld", static_cast<long long>(f.GetFID()));
      name_ = id;
    }
    const int class_field = f.GetFieldIndex("fvss_class");
    if (class_field < 0 || !f.IsFieldSetAndNotNull(class_field))
      return fail("has no fvss_class (runway, taxiway, apron, water, river or shore)");
    const std::string class_text = f.GetFieldAsString(class_field);
    const auto kind = class_of(class_text);
    if (!kind) return fail("unknown fvss_class '" + class_text + "' (runway, taxiway, apron, water, river or shore)");
    Feature base;
    base.kind = *kind;
    base.name = name_;
    if (auto st = properties(f, base); !st) return st;
    OGRGeometry* g = f.GetGeometryRef();
    if (!g || g->IsEmpty()) return fail("has no geometry");
    std::unique_ptr<OGRGeometry> geometry(g->clone());
    if (!geometry->IsValid()) return fail("has an invalid geometry (a self-intersecting ring, or a hole outside its shell)");
    if (geometry->transform(&to_frame_) != OGRERR_NONE) return fail("cannot be placed in the frame: " + take_gdal_error());
    return parts(*geometry, base, out);
  }

 private:
  Status fail(const std::string& what) const { return Error{path_ + ": feature '" + name_ + "' " + what}; }

  Result<std::optional<double>> number(OGRFeature& f, const char* field) const {
    const int i = f.GetFieldIndex(field);
    if (i < 0 || !f.IsFieldSetAndNotNull(i)) return std::optional<double>{};
    const auto values = numbers_in(f.GetFieldAsString(i));
    if (!values || values->size() != 1) return Error{path_ + ": feature '" + name_ + "': " + field + " is not a number"};
    return std::optional<double>{(*values)[0]};
  }

  Status elevation_in_range(double e, const char* what) const {
    if (e < kLowestElevation || e > kHighestElevation)
      return fail(std::string(what) + " " + std::to_string(e) + " m is outside " + std::to_string(int(kLowestElevation)) +
                  ".." + std::to_string(int(kHighestElevation)) + " m (feet given as metres?)");
    return Ok{};
  }

  Status properties(OGRFeature& f, Feature& feature) {
    auto elevation = number(f, "elevation_m");
    if (!elevation) return elevation.take_error();
    feature.elevation_m = *elevation;
    if (feature.elevation_m)
      if (auto st = elevation_in_range(*feature.elevation_m, "elevation_m"); !st) return st;
    auto width = number(f, "width_m");
    if (!width) return width.take_error();
    feature.width_m = *width;
    if (feature.width_m && !(*feature.width_m > 0 && *feature.width_m < 1e5)) return fail("width_m must be positive");
    const int profile = f.GetFieldIndex("profile");
    if (profile >= 0 && f.IsFieldSetAndNotNull(profile)) {
      if (feature.kind != FeatureClass::kRunway) return fail("has a profile; only a runway follows one");
      if (feature.elevation_m) return fail("has both elevation_m and a profile");
      const auto values = numbers_in(f.GetFieldAsString(profile));
      if (!values || values->size() % 3 != 0 || values->size() < 6)
        return fail("profile must be two or more points 'x y elevation_m'");
      for (std::size_t i = 0; i < values->size(); i += 3) {
        double x = (*values)[i], y = (*values)[i + 1];
        if (!to_frame_.Transform(1, &x, &y)) return fail("profile point cannot be placed in the frame");
        if (auto st = elevation_in_range((*values)[i + 2], "profile elevation"); !st) return st;
        feature.profile.push_back({{x, y}, (*values)[i + 2]});
      }
    }
    return Ok{};
  }

  // The polygon's rings into the feature: the outer one counter-clockwise, holes clockwise.
  Status add_rings(const OGRPolygon& p, Feature& feature) const {
    for (int r = -1; r < p.getNumInteriorRings(); ++r) {
      Ring ring = ring_of(r < 0 ? *p.getExteriorRing() : *p.getInteriorRing(r));
      const double area = signed_area(ring);
      if (ring.size() < 3 || !(std::abs(area) > 0)) return fail("has a ring of fewer than 3 points or no area");
      if ((area > 0) != (r < 0)) std::reverse(ring.begin(), ring.end());
      feature.polygon.push_back(std::move(ring));
    }
    return Ok{};
  }

  Status polygon(const OGRPolygon& p, Feature feature, FeatureSet& out) {
    if (!wants_polygon(feature.kind)) return fail(std::string("is a polygon; a ") + feature_class_name(feature.kind) + " is a line");
    if (auto st = add_rings(p, feature); !st) return st;
    out.features.push_back(std::move(feature));
    return Ok{};
  }

  Status line(const OGRLineString& l, Feature feature, FeatureSet& out) {
    if (!wants_line(feature.kind)) return fail(std::string("is a line; a ") + feature_class_name(feature.kind) + " is a polygon");
    if (feature.kind == FeatureClass::kRiver && !feature.width_m) return fail("is a river line without width_m");
    if (l.getNumPoints() < 2) return fail("is a line of fewer than 2 points");
    for (int i = 0; i < l.getNumPoints(); ++i) feature.line.push_back({l.getX(i), l.getY(i)});
    if (feature.kind == FeatureClass::kRiver) {
      // A river line is the water its width covers: its outline (round ends) is the polygon.
      std::unique_ptr<OGRGeometry> water(l.Buffer(0.5 * *feature.width_m, 8));
      if (!water || wkbFlatten(water->getGeometryType()) != wkbPolygon)
        return fail("cannot be widened into one polygon: " + take_gdal_error());
      if (auto st = add_rings(*water->toPolygon(), feature); !st) return st;
    }
    out.features.push_back(std::move(feature));
    return Ok{};
  }

  // Multi-part geometries become one feature per part, each named as the whole.
  Status parts(const OGRGeometry& g, const Feature& base, FeatureSet& out) {
    switch (wkbFlatten(g.getGeometryType())) {
      case wkbPolygon: return polygon(*g.toPolygon(), base, out);
      case wkbLineString: return line(*g.toLineString(), base, out);
      case wkbMultiPolygon:
      case wkbMultiLineString:
      case wkbGeometryCollection:
        for (const OGRGeometry* part : *g.toGeometryCollection())
          if (auto st = parts(*part, base, out); !st) return st;
        return Ok{};
      default: return fail(std::string("has a geometry of type ") + g.getGeometryName() + " (polygons and lines only)");
    }
  }

  std::string path_;
  OGRCoordinateTransformation& to_frame_;
  std::string name_;
};

}  // namespace

Result<FeatureSet> read_features(const std::string& path, const std::optional<std::string>& crs,
                                 const formats::Frame& frame) {
  ensure_gdal_ready();
  std::unique_ptr<GDALDataset> ds(
      GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR));
  if (!ds) {
    const std::string why = take_gdal_error();
    return Error{path + ": not a vector file OGR reads" + (why.empty() ? "" : " (" + why + ")")};
  }
  auto frame_ref = frame_srs(frame);
  if (!frame_ref) return frame_ref.take_error();
  std::optional<OGRSpatialReference> user;
  if (crs) {
    auto s = srs_from_user(*crs, "features CRS");
    if (!s) return s.take_error();
    user = std::move(*s);
  }
  FeatureSet out;
  out.source = path;
  CrsTransforms transforms;
  for (OGRLayer* layer : ds->GetLayers()) {
    OGRSpatialReference file_srs;
    if (user) {
      file_srs = *user;
    } else if (const OGRSpatialReference* own = layer->GetSpatialRef()) {
      file_srs = *own;
      file_srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    } else {
      return Error{path + ": layer '" + std::string(layer->GetName()) +
                   "' has no coordinate reference system; give the file's CRS (for example EPSG:4326)"};
    }
    auto to_frame = transforms.between(file_srs, *frame_ref);
    if (!to_frame) return Error{path + ": " + to_frame.error()};
    Reader reader(path, **to_frame);
    layer->ResetReading();
    for (auto& f : *layer)
      if (auto st = reader.read(*f, out); !st) return st.take_error();
  }
  if (out.features.empty()) return Error{path + ": no features"};
  return out;
}

}  // namespace fvss::pipeline
