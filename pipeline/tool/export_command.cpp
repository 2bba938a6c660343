// fvss-db export DB --format osgb|flt|gltf OUT: the database for other image generators.
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "pipeline/export/database_export.h"
#include "pipeline/tool/commands.h"

namespace fvss::pipeline::tool {
namespace {

struct ExportOptions {
  std::string database;
  std::string format;
  std::string output;
};

int run_export(const ExportOptions& options) {
  const std::map<std::string, ExportFormat> formats = {
      {"osgb", ExportFormat::kOsgb}, {"flt", ExportFormat::kOpenFlight}, {"gltf", ExportFormat::kGltf}};
  const auto format = formats.find(options.format);
  if (format == formats.end()) {
    std::fprintf(stderr, "fvss-db: error: --format '%s' is not one of osgb, flt, gltf\n", options.format.c_str());
    return 2;
  }
  auto report = export_database(options.database, format->second, options.output);
  if (!report) {
    std::fprintf(stderr, "fvss-db: error: %s\n", report.error().c_str());
    return 1;
  }
  std::printf("%s: %zu tiles, %zu shared models, %zu culture instances, %zu files\n", options.output.c_str(),
              report->tiles, report->models, report->instances, report->files);
  return 0;
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "Write a database as OpenSceneGraph (osgb), OpenFlight (flt) or glTF");
  cmd->add_option("database", options->database, "The database directory")->required();
  cmd->add_option("--format", options->format, "osgb (PagedLOD tree), flt (one file per tile) or gltf (one .glb per tile)")
      ->required();
  cmd->add_option("output", options->output, "A new folder for the exported files")->required();
  cmd->callback([options, &exit_code] { exit_code = run_export(*options); });
}

}  // namespace fvss::pipeline::tool
