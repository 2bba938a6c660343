#include "runtime/measure/paging_plots.h"

#include <cstdio>
#include <sstream>
#include <string>

#include "runtime/report/gnuplot.h"

namespace fvss::measure {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string preamble(const fs::path& png, int width, int height) {
  std::ostringstream s;
  s << "set terminal pngcairo size " << width << "," << height << " font 'DejaVu Sans,10' noenhanced\n"
    << "set output " << quoted(png.string()) << "\n"
    << "set datafile separator ','\nset datafile columnheaders\nset grid\n";
  return s.str();
}

std::string title(const PlotInputs& in, const std::string& what) {
  const auto& j = in.summary;
  char budget[64];
  std::snprintf(budget, sizeof budget, "%.0f MiB", j["budget_bytes"].get<double>() / 1048576.0);
  return what + ": " + j["route"].get<std::string>() + " (" + j["pager"].get<std::string>() + ", budget " + budget +
         (j["deterministic"].get<bool>() ? ", deterministic" : "") + ")";
}

std::string memory_script(const PlotInputs& in, const fs::path& png) {
  const std::string csv = quoted((in.directory / "frames.csv").string());
  const double budget_mib = in.summary["budget_bytes"].get<double>() / 1048576.0;
  std::ostringstream s;
  s << preamble(png, 1100, 600) << "set title " << quoted(title(in, "Memory")) << "\n"
    << "set xlabel 'time since the route began (s)'\nset ylabel 'MiB'\nset key top left box opaque\nset yrange [0:*]\n"
    << "plot " << csv << " using 'time_s':(column('resident_bytes')/1048576) with lines lw 2 lc rgb '#1f77b4' title 'resident tiles (CPU + GPU estimate)', \\\n"
    << "     " << csv << " using 'time_s':(column('cpu_bytes')/1048576) with lines lw 1 lc rgb '#2ca02c' title 'CPU side', \\\n"
    << "     " << csv << " using 'time_s':(column('gpu_bytes')/1048576) with lines lw 1 lc rgb '#9467bd' title 'GPU side (estimate)', \\\n"
    << "     " << csv << " using 'time_s':(column('rss_bytes')/1048576) with lines lw 1 dt 2 lc rgb '#7f7f7f' title 'process RSS', \\\n"
    << "     " << budget_mib << " with lines lw 2 dt 3 lc rgb '#d62728' title 'budget'\n";
  return s.str();
}

std::string latency_script(const PlotInputs& in, const fs::path& png) {
  const auto& lat = in.summary["paging"]["latency_ms"];
  const double p50 = lat["p50"], p95 = lat["p95"], p99 = lat["p99"], max = lat["max"];
  const double width = std::max(max / 60, 0.1);  // about 60 bins over the range
  std::ostringstream s;
  s << preamble(png, 1000, 600) << "set title " << quoted(title(in, "Tile load latency, request to ready")) << "\n"
    << "set xlabel 'latency (ms)'\nset ylabel 'tiles'\nset style fill solid 0.6\nset boxwidth " << width * 0.9 << "\n"
    << "set xrange [0:" << max + 2 * width << "]\nset yrange [0:*]\n"
    << "bin(x) = " << width << " * floor(x / " << width << ") + " << width / 2 << "\n"
    << "set arrow from " << p50 << ", graph 0 to " << p50 << ", graph 1 nohead lc rgb '#2ca02c' lw 2\n"
    << "set arrow from " << p95 << ", graph 0 to " << p95 << ", graph 1 nohead lc rgb '#ff7f0e' lw 2\n"
    << "set arrow from " << p99 << ", graph 0 to " << p99 << ", graph 1 nohead lc rgb '#d62728' lw 2\n"
    << "set label 'p50 " << p50 << " ms' at " << p50 << ", graph 0.95 offset 0.5,0\n"
    << "set label 'p95 " << p95 << " ms' at " << p95 << ", graph 0.88 offset 0.5,0\n"
    << "set label 'p99 " << p99 << " ms' at " << p99 << ", graph 0.81 offset 0.5,0\n";
  if (lat["count"].get<long>() == 0)
    s << "set label 'no tile was made ready during the route' at graph 0.3, graph 0.5\nset yrange [0:1]\n"
      << "plot -1 notitle\n";
  else
    s << "plot " << quoted((in.directory / "latency.csv").string())
      << " using (bin(column('latency_s') * 1000)):(1.0) smooth freq with boxes lc rgb '#1f77b4' title 'tiles'\n";
  return s.str();
}

std::string late_script(const PlotInputs& in, const fs::path& png) {
  const std::string csv = quoted((in.directory / "frames.csv").string());
  const auto& p = in.summary["paging"];
  char late_total[32];
  std::snprintf(late_total, sizeof late_total, "%.3f", p["late_time_total_s"].get<double>());
  std::ostringstream s;
  s << preamble(png, 1100, 800) << "set multiplot layout 2,1 title "
    << quoted(title(in, "Late tiles along the route")) << " . \"\\n\" . "
    << quoted(std::to_string(p["late_tiles"].get<long>()) + " late tiles, " + std::string(late_total) + " s late in total")
    << "\nset ylabel 'late tiles (needed now, not ready)'\nunset xlabel\nset yrange [0:*]\n"
    << "plot " << csv << " using 'distance_km':(column('phase') == 1 ? column('late_tiles') : 1/0) with impulses lw 2 lc rgb '#d62728' title 'late tiles', \\\n"
    << "     " << csv << " using 'distance_km':(column('phase') == 1 ? column('queued_now') : 1/0) with lines lc rgb '#ff7f0e' title 'queued, needed now'\n"
    << "set ylabel 'altitude (m MSL)'\nset xlabel 'distance flown (km)'\nset yrange [0:*]\n"
    << "plot " << csv << " using 'distance_km':(column('phase') == 1 ? column('altitude_m') : 1/0) with lines lw 2 lc rgb '#1f77b4' title 'altitude', \\\n"
    << "     " << csv << " using 'distance_km':(column('phase') == 1 ? column('altitude_m') - column('height_agl_m') : 1/0) with filledcurves y1=0 lc rgb '#a6761d' fs transparent solid 0.4 title 'ground below', \\\n"
    << "     " << csv << " using 'distance_km':(column('phase') == 1 && column('late_tiles') > 0 ? column('altitude_m') : 1/0) with points pt 7 ps 0.6 lc rgb '#d62728' title 'late here'\n"
    << "unset multiplot\n";
  return s.str();
}

std::string map_script(const PlotInputs& in, const fs::path& png) {
  const formats::Manifest& m = in.manifest;
  const std::string tiles = quoted((in.directory / "tiles.csv").string());
  const std::string frames = quoted((in.directory / "frames.csv").string());
  std::ostringstream s;
  s << preamble(png, 1000, 900) << "set title " << quoted(title(in, "Route over " + m.name + ", tiles by the level shown")) << "\n"
    << "set xlabel 'east (km, database frame)'\nset ylabel 'north (km)'\nset size ratio -1\nunset grid\n"
    << "set xrange [" << m.data_min_x_m / 1000 << ":" << m.data_max_x_m / 1000 << "]\n"
    << "set yrange [" << m.data_min_y_m / 1000 << ":" << m.data_max_y_m / 1000 << "]\n"
    << "set cbrange [-0.5:" << in.finest_level + 0.5 << "]\nset cbtics 1\nset cblabel 'level drawn (finest shown)'\n"
    << "set palette defined (0 '#f7fbff', 1 '#c6dbef', 2 '#6baed6', 3 '#2171b5', 4 '#08306b', 5 '#41ab5d', 6 '#fe9929', 7 '#cc4c02', 8 '#67000d')\n"
    << "set palette maxcolors " << in.finest_level + 1 << "\nset style fill solid 1.0 noborder\n"
    << "plot ";
  if (in.any_tile_drawn)
    s << tiles << " using ((column('min_x_km') + column('max_x_km')) / 2):((column('min_y_km') + column('max_y_km')) / 2)"
      << ":((column('max_x_km') - column('min_x_km')) / 2):((column('max_y_km') - column('min_y_km')) / 2):'level'"
      << " with boxxyerror lc palette notitle, \\\n     ";
  s << frames << " using (column('east_m') / 1000):(column('north_m') / 1000) with lines lw 2 lc rgb 'black' title 'route', \\\n"
    << "     " << frames << " using (column('east_m') / 1000):(column('late_tiles') > 0 ? column('north_m') / 1000 : 1/0)"
    << " with points pt 7 ps 0.8 lc rgb '#ff00ff' title 'late tiles here'\n";
  return s.str();
}

}  // namespace

Status write_paging_plots(const PlotInputs& in) {
  const fs::path& d = in.directory;
  if (auto s = report::plot_script_png([&](const fs::path& out) { return memory_script(in, out); }, d / "memory.png"); !s) return s;
  if (auto s = report::plot_script_png([&](const fs::path& out) { return latency_script(in, out); }, d / "latency.png"); !s) return s;
  if (auto s = report::plot_script_png([&](const fs::path& out) { return late_script(in, out); }, d / "late.png"); !s) return s;
  return report::plot_script_png([&](const fs::path& out) { return map_script(in, out); }, d / "map.png");
}

}  // namespace fvss::measure
