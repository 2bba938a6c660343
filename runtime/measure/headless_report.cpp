#include "runtime/measure/headless_report.h"

#include <algorithm>
#include <vector>

#include "formats/file_write.h"
#include "runtime/measure/paging_plots.h"
#include "runtime/report/csv_table.h"

namespace fvss::measure {
namespace {

report::CsvTable frames_table(const std::vector<FrameRecord>& records) {
  report::CsvTable t({"phase", "time_s", "distance_km", "east_m", "north_m", "altitude_m", "height_agl_m", "tiles_resident",
                      "tiles_drawn", "finest_drawn_level", "resident_bytes", "cpu_bytes", "gpu_bytes", "rss_bytes",
                      "queued_now", "queued_predicted", "queued_background", "in_flight", "requests_issued",
                      "requests_completed", "requests_cancelled", "requests_failed", "evictions", "late_tiles",
                      "loads_ready", "latency_max_s", "selection_ms", "update_ms"});
  for (const FrameRecord& r : records) {
    const double row[] = {double(r.phase), r.time_s, r.distance_m / 1000, r.east_m, r.north_m, r.altitude_m, r.height_agl_m,
                          double(r.tiles_resident), double(r.tiles_drawn), double(r.finest_drawn_level),
                          double(r.resident_bytes), double(r.cpu_bytes), double(r.gpu_bytes), double(r.rss_bytes),
                          double(r.queued_now), double(r.queued_predicted), double(r.queued_background),
                          double(r.in_flight), double(r.issued), double(r.completed), double(r.cancelled),
                          double(r.failed), double(r.evictions), double(r.late_tiles), double(r.loads_ready),
                          r.latency_max_s, r.selection_ms, r.update_ms};
    t.add_row(row);
  }
  return t;
}

report::CsvTable latency_table(const paging::PagerStats& stats) {
  report::CsvTable t({"latency_s"});
  for (double l : stats.load_latency_s) t.add_row(std::span<const double>(&l, 1));
  return t;
}

// Coarse first, so that a finer tile drawn over the same ground paints over it.
report::CsvTable tiles_table(const HeadlessFlight& f) {
  std::vector<formats::TileKey> keys(f.drawn_ever().begin(), f.drawn_ever().end());
  std::sort(keys.begin(), keys.end());
  report::CsvTable t({"min_x_km", "min_y_km", "max_x_km", "max_y_km", "level"});
  for (const formats::TileKey& key : keys) {
    const paging::Square s = f.pager().layout().square(key);
    const double row[] = {s.min_x_m / 1000, s.min_y_m / 1000, (s.min_x_m + s.size_m) / 1000,
                          (s.min_y_m + s.size_m) / 1000, double(key.level)};
    t.add_row(row);
  }
  return t;
}

}  // namespace

Status write_headless_report(const HeadlessResult& result, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{"--report " + dir.string() + ": " + ec.message()};
  // An older summary would make a half-rewritten report look complete.
  std::filesystem::remove(dir / "summary.json", ec);
  const HeadlessFlight& f = *result.flight;
  const nlohmann::ordered_json summary = headless_summary(result);
  if (auto s = frames_table(f.records()).write(dir / "frames.csv"); !s) return s;
  if (auto s = latency_table(f.pager().stats()).write(dir / "latency.csv"); !s) return s;
  if (auto s = tiles_table(f).write(dir / "tiles.csv"); !s) return s;
  PlotInputs plots{dir, summary, f.manifest(), f.pager().layout().finest_level(), !f.drawn_ever().empty()};
  if (auto s = write_paging_plots(plots); !s) return s;
  return formats::write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace fvss::measure
