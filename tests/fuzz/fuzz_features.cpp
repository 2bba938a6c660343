// libFuzzer target for the vector-feature reader (pipeline/ingest/feature_reader.h) and what
// the build makes of what it accepts: no crash, hang or sanitizer report on any GeoJSON text.
// The bytes are a file in GDAL's memory filesystem, read in a local transverse Mercator at
// Shenyang Taoxian (the shipped airfield's frame; features without a CRS are taken as
// longitude/latitude). A feature set that is read is snapped onto a build's vertex lattice
// (CGAL's snap rounding, feature_graph.h) and its surface queried; every refusal carries a
// message. XML text is left out: GDAL's XML vector drivers (GML, KML, GPX) then take the file,
// and their expat parser leaks on malformed input (GDAL 3.6, third-party); our reader sees the
// features they produce as it sees GeoJSON's.
#include <cpl_vsi.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "formats/manifest.h"
#include "pipeline/features/feature_field.h"
#include "pipeline/features/feature_graph.h"
#include "pipeline/ingest/feature_reader.h"
#include "pipeline/ingest/gdal_session.h"

namespace {

fvss::formats::Frame taoxian_frame() {
  fvss::formats::Frame f;
  f.origin_latitude_deg = 41.64;
  f.origin_longitude_deg = 123.48;
  f.proj_definition = "+proj=tmerc +lat_0=41.64 +lon_0=123.48 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs";
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::size_t first = 0;
  while (first < size && (data[first] == ' ' || data[first] == '\n' || data[first] == '\r' || data[first] == '\t')) ++first;
  if (first < size && data[first] == '<') return 0;
  fvss::pipeline::ensure_gdal_ready();
  const std::string path = "/vsimem/fuzz_features.geojson";
  VSILFILE* f = VSIFileFromMemBuffer(path.c_str(), const_cast<GByte*>(data), static_cast<vsi_l_offset>(size), FALSE);
  if (!f) return 0;
  VSIFCloseL(f);
  auto set = fvss::pipeline::read_features(path, std::string("EPSG:4326"), taoxian_frame());
  VSIUnlink(path.c_str());
  if (!set.ok()) {
    if (set.error().empty()) std::abort();
    return 0;
  }
  // A 61 km square of 30 m posts around the origin, on the lattice of a 6-level build.
  const fvss::pipeline::FeatureField field = fvss::pipeline::FeatureField::outlines(*set);
  const fvss::pipeline::GridPlacement placement{-30720.0, -30720.0, 30.0, 2049, 2049};
  const fvss::pipeline::FeatureLattice lattice{-30720.0, -30720.0, 30.0 / 256, 256 * 256, 8, 8};
  auto graph = fvss::pipeline::FeatureGraph::make(field, nullptr, placement, lattice);
  if (!graph.ok() && graph.error().empty()) std::abort();
  for (double x = -2000; x <= 2000; x += 500) (void)field.height_m({x, 0.5 * x}, 50.0);
  return 0;
}
