// Thread-safe reading of one source: every thread borrows its own GDAL dataset handle (GDAL
// handles are not thread-safe, and one shared handle behind a mutex would serialise the build's
// workers). Sources stored as one huge block (USGS ASCII DEM) are the exception: each handle
// would cache its own copy of the whole raster, so they get a single handle, borrowed in turn.
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <vector>

#include <ogr_spatialref.h>

#include "formats/result.h"
#include "pipeline/ingest/gdal_session.h"
#include "pipeline/ingest/pixel_mapper.h"
#include "pipeline/ingest/pixel_rect.h"
#include "pipeline/ingest/source_georef.h"

class GDALRasterBand;

namespace fvss::pipeline {

// Where the crop sits in the source: crop pixel (c, r) is source pixel (col0 + c, row0 + r),
// columns taken modulo the width for sources that wrap in longitude.
struct CropPlacement {
  long long col0 = 0, row0 = 0;
  long long width = 0, height = 0;
};

struct SourceHandle {
  DatasetPtr dataset;
  GDALRasterBand* band = nullptr;
  PixelMapper mapper;
};

class ReaderPool {
 public:
  // Every handle maps posts with a clone of `mapper`.
  ReaderPool(SourceGeoref georef, PixelMapper mapper, CropPlacement crop);

  class Lease {
   public:
    Lease(const ReaderPool* pool, std::unique_ptr<SourceHandle> h) : pool_(pool), handle_(std::move(h)) {}
    Lease(Lease&&) = default;
    ~Lease();
    SourceHandle& operator*() const { return *handle_; }
    SourceHandle* operator->() const { return handle_.get(); }

   private:
    const ReaderPool* pool_;
    std::unique_ptr<SourceHandle> handle_;
  };

  Result<Lease> acquire() const;

  const SourceGeoref& georef() const { return georef_; }
  const CropPlacement& crop() const { return crop_; }

  // Heights in metres (NaN = void: declared no-data, non-finite or implausible) of a rectangle
  // of crop pixels, row-major from the rectangle's first (northern for north-up) row.
  Status read(SourceHandle& h, const PixelRect& rect, std::vector<float>& heights_m) const;

 private:
  Result<std::unique_ptr<SourceHandle>> open_handle() const;

  SourceGeoref georef_;
  PixelMapper mapper_;
  CropPlacement crop_;
  std::size_t max_handles_;
  mutable std::mutex mutex_;
  mutable std::condition_variable returned_;
  mutable std::vector<std::unique_ptr<SourceHandle>> idle_;
  mutable std::size_t open_count_ = 0;
};

}  // namespace fvss::pipeline
