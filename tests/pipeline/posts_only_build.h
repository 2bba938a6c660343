// A database meshed from its posts alone: the library's build of a surface given without its
// source files (no source samples between the posts become vertices). What a build did before
// the bound held against the samples, kept for the tests that show such a database refused.
#pragma once

#include <filesystem>
#include <string>

#include "formats/result.h"
#include "pipeline/assembly/build_driver.h"
#include "pipeline/ingest/open_surface.h"

namespace fvss::test {

inline Status build_posts_only(const std::filesystem::path& source, const std::filesystem::path& dir,
                               const std::string& frame, double max_error_m) {
  pipeline::SurfaceOptions surface_options;
  surface_options.inputs = {source.string()};
  surface_options.frame = frame;
  auto surface = pipeline::open_surface(surface_options);
  if (!surface) return surface.take_error();
  pipeline::BuildOptions options;
  options.output_dir = dir.string();
  options.plan.max_error_m = max_error_m;
  options.progress = false;
  auto built = pipeline::build_database(**surface, options);
  if (!built) return built.take_error();
  return Ok{};
}

}  // namespace fvss::test
