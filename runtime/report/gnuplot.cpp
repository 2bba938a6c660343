#include "runtime/report/gnuplot.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fstream>
#include <sstream>

#include "formats/file_write.h"
#include "runtime/report/csv_table.h"

extern char** environ;

namespace fvss::report {
namespace {

// A gnuplot single-quoted string: only the quote itself needs escaping (doubled).
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

Result<std::vector<std::string>> csv_header(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line)) return Error{"cannot read the header of " + csv.string()};
  std::vector<std::string> names;
  std::stringstream s(line);
  for (std::string name; std::getline(s, name, ',');) names.push_back(name);
  return names;
}

// Runs `gnuplot script`, its stderr into `log`; returns its exit status (or -1).
int run_gnuplot(const std::filesystem::path& script, const std::filesystem::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  const std::string script_path = script.string();
  char* argv[] = {const_cast<char*>("gnuplot"), const_cast<char*>(script_path.c_str()), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string gnuplot_script(const Figure& f, const std::filesystem::path& csv, const std::filesystem::path& png) {
  std::ostringstream s;
  s << "set terminal pngcairo size " << f.width << "," << f.height << " font 'DejaVu Sans,10' noenhanced\n"
    << "set output " << quoted(png.string()) << "\n"
    << "set datafile separator ','\n"
    << "set datafile columnheaders\n"
    << "set grid\n"
    << "set key top right\n"
    << "set multiplot layout " << f.panels.size() << ",1 title " << quoted(f.title) << "\n";
  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    const Panel& panel = f.panels[p];
    s << "set ylabel " << quoted(panel.y_label) << "\n";
    s << (p + 1 == f.panels.size() ? "set xlabel " + quoted(f.x_label) : std::string("unset xlabel")) << "\n";
    s << "plot ";
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      const Series& ser = panel.series[i];
      s << (i ? ", \\\n     " : "") << quoted(csv.string()) << " using " << quoted(f.x_column) << ":"
        << quoted(ser.column) << " with lines lw 1.5 title " << quoted(ser.label);
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

Status plot_png(const Figure& f, const std::filesystem::path& csv, const std::filesystem::path& png) {
  auto header = csv_header(csv);
  if (!header) return header.take_error();
  auto known = [&](const std::string& c) {
    for (const std::string& h : *header)
      if (h == c) return true;
    return false;
  };
  if (!known(f.x_column)) return Error{"plot " + png.string() + ": no column '" + f.x_column + "' in " + csv.string()};
  for (const Panel& p : f.panels)
    for (const Series& s : p.series)
      if (!known(s.column)) return Error{"plot " + png.string() + ": no column '" + s.column + "' in " + csv.string()};

  return plot_script_png([&](const std::filesystem::path& output) { return gnuplot_script(f, csv, output); }, png);
}

Status plot_script_png(const std::function<std::string(const std::filesystem::path& output)>& script,
                       const std::filesystem::path& png) {
  const std::filesystem::path partial = png.string() + ".partial";
  const std::filesystem::path script_path = png.string() + ".gp";
  const std::filesystem::path log = png.string() + ".log";
  // The script that is kept names the final PNG; the one run writes the partial file.
  if (auto st = formats::write_file_atomically(script_path, script(png)); !st) return st;
  const std::filesystem::path run_script = script_path.string() + ".run";
  if (auto st = formats::write_file_atomically(run_script, script(partial)); !st) return st;
  const int status = run_gnuplot(run_script, log);
  std::filesystem::remove(run_script);
  std::string first_line;
  if (std::ifstream in(log); in) std::getline(in, first_line);
  if (status != 0 || !std::filesystem::exists(partial)) {
    std::filesystem::remove(partial);
    return Error{"gnuplot failed on " + script_path.string() +
                 (status < 0 ? ": cannot run gnuplot (install gnuplot-nox)" : first_line.empty() ? "" : ": " + first_line)};
  }
  std::filesystem::remove(log);
  std::error_code ec;
  std::filesystem::rename(partial, png, ec);
  if (ec) return Error{"cannot write " + png.string() + ": " + ec.message()};
  return Ok{};
}

}  // namespace fvss::report
