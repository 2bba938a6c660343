#include "pipeline/ingest/source_reader.h"

#include <gdal_priv.h>

#include <cmath>

#include "pipeline/ingest/vertical_units.h"

namespace fvss::pipeline {
namespace {

// Above this a block is "the whole raster" in practice (USGS DEM): one handle only.
constexpr std::size_t kSharedHandleBlockBytes = 32u << 20;
constexpr std::size_t kMaxHandles = 16;

}  // namespace

ReaderPool::ReaderPool(SourceGeoref georef, PixelMapper mapper, CropPlacement crop)
    : georef_(std::move(georef)),
      mapper_(std::move(mapper)),
      crop_(crop),
      max_handles_(georef_.block_bytes > kSharedHandleBlockBytes ? 1 : kMaxHandles) {}

ReaderPool::Lease::~Lease() {
  if (!handle_) return;
  std::lock_guard lock(pool_->mutex_);
  pool_->idle_.push_back(std::move(handle_));
  pool_->returned_.notify_one();
}

Result<std::unique_ptr<SourceHandle>> ReaderPool::open_handle() const {
  auto ds = open_raster(georef_.path);
  if (!ds) return ds.take_error();
  auto mapper = mapper_.clone();  // under the pool's lock: clones are never made concurrently
  if (!mapper) return mapper.take_error();
  auto h = std::make_unique<SourceHandle>(SourceHandle{std::move(ds.value()), nullptr, std::move(mapper.value())});
  h->band = h->dataset->GetRasterBand(1);
  return h;
}

Result<ReaderPool::Lease> ReaderPool::acquire() const {
  std::unique_lock lock(mutex_);
  returned_.wait(lock, [&] { return !idle_.empty() || open_count_ < max_handles_; });
  if (!idle_.empty()) {
    auto h = std::move(idle_.back());
    idle_.pop_back();
    return Lease(this, std::move(h));
  }
  ++open_count_;
  auto h = open_handle();
  if (!h) {
    --open_count_;
    return h.take_error();
  }
  return Lease(this, std::move(h.value()));
}

Status ReaderPool::read(SourceHandle& h, const PixelRect& rect, std::vector<float>& out) const {
  const long long w = rect.width(), rows = rect.height();
  out.resize(rect.area());
  const long long source_w = georef_.width_px;
  long long done = 0;
  while (done < w) {
    long long col = crop_.col0 + rect.c0 + done;
    if (georef_.wraps_longitude) col = ((col % source_w) + source_w) % source_w;
    const long long run = std::min(w - done, source_w - col);
    const CPLErr err = h.band->RasterIO(GF_Read, static_cast<int>(col), static_cast<int>(crop_.row0 + rect.r0),
                                        static_cast<int>(run), static_cast<int>(rows), out.data() + done,
                                        static_cast<int>(run), static_cast<int>(rows), GDT_Float32, sizeof(float),
                                        static_cast<GSpacing>(w) * sizeof(float), nullptr);
    if (err != CE_None) {
      const std::string why = take_gdal_error();
      return Error{georef_.path + ": read failed (the file may be truncated or corrupt" +
                   (why.empty() ? ")" : ": " + why + ")")};
    }
    done += run;
  }
  const bool has_nodata = georef_.nodata.has_value();
  const float nodata = has_nodata ? static_cast<float>(*georef_.nodata) : 0.0f;
  for (float& v : out) {
    const double m = georef_.to_metres(v);
    v = (has_nodata && v == nodata) || !plausible_height(m) ? NAN : static_cast<float>(m);
  }
  return Ok{};
}

}  // namespace fvss::pipeline
