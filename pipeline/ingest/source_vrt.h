// A source as GDAL should have seen it: an in-memory VRT of the source's pixels (optionally a
// crop), with the CRS it declares or --source-crs, the global-grid rule applied
// (source_georef.h), heights in metres as Float32, and voids as -32767 (the USGS DEM and DTED
// no-data value). Conversions copy or warp from it, in blocks, with GDAL's own writers.
#pragma once

#include <optional>
#include <string>

#include "formats/result.h"
#include "pipeline/ingest/gdal_session.h"
#include "pipeline/ingest/open_surface.h"
#include "pipeline/ingest/pixel_rect.h"
#include "pipeline/ingest/source_georef.h"

namespace fvss::pipeline {

inline constexpr double kVoidValue = -32767.0;

struct SourceVrt {
  DatasetPtr source;  // must outlive the VRT
  DatasetPtr vrt;
  SourceGeoref georef;
};

// The source's pixels covering `bounds` (all of it without bounds); fails when the bounds miss
// the source.
Result<SourceVrt> open_source_vrt(const std::string& path, const std::string& source_crs,
                                  const std::optional<RegionBounds>& bounds);

}  // namespace fvss::pipeline
