#include "pipeline/ingest/source_files.h"

#include <gdal.h>
#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "pipeline/ingest/gdal_session.h"

namespace fvss::pipeline {
namespace {

namespace fs = std::filesystem;

bool looks_like_glob(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

// Sidecar files GDAL would otherwise identify as datasets of their own.
bool is_sidecar(const fs::path& p) {
  const std::string name = p.filename().string();
  const auto ends_with = [&](const char* suffix) {
    const std::string s(suffix);
    return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  return ends_with(".aux.xml") || ends_with(".ovr") || ends_with(".ige") || ends_with(".rrd") ||
         ends_with(".msk");
}

bool gdal_identifies(const fs::path& p) {
  if (is_sidecar(p)) return false;
  const char* const no_siblings[] = {nullptr};
  return GDALIdentifyDriverEx(p.c_str(), GDAL_OF_RASTER, nullptr, const_cast<char**>(no_siblings)) != nullptr;
}

Result<std::vector<std::string>> rasters_in_directory(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_regular_file(ec) && gdal_identifies(it->path())) found.push_back(it->path().string());
  }
  if (ec) return Error{dir + ": cannot list the directory (" + ec.message() + ")"};
  if (found.empty()) return Error{dir + ": the directory holds no raster GDAL can read"};
  std::sort(found.begin(), found.end());
  return found;
}

Result<std::vector<std::string>> glob_matches(const std::string& pattern) {
  glob_t g{};
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
  std::vector<std::string> found;
  if (rc == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i)
      if (fs::is_regular_file(g.gl_pathv[i])) found.emplace_back(g.gl_pathv[i]);
  globfree(&g);
  if (found.empty()) return Error{"no file matches '" + pattern + "'"};
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

Result<std::vector<std::string>> expand_inputs(const std::vector<std::string>& inputs) {
  ensure_gdal_ready();
  if (inputs.empty()) return Error{"no input elevation file given"};
  std::vector<std::string> files;
  std::set<std::string> seen;
  const auto add = [&](const std::string& f) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(f, ec);
    if (seen.insert(ec ? f : canonical.string()).second) files.push_back(f);
  };
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (fs::is_directory(input, ec)) {
      auto found = rasters_in_directory(input);
      if (!found) return found.take_error();
      for (const auto& f : *found) add(f);
    } else if (!fs::exists(input, ec) && looks_like_glob(input)) {
      auto found = glob_matches(input);
      if (!found) return found.take_error();
      for (const auto& f : *found) add(f);
    } else {
      add(input);
    }
  }
  return files;
}

}  // namespace fvss::pipeline
