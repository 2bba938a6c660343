// fvss-db export DB --format osgb|flt|3dtiles OUT, and fvss-db export MODEL.fvm --format glb
// OUT.glb: the database (or a model) for other image generators and tools.
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "pipeline/export/database_export.h"
#include "pipeline/tool/commands.h"

namespace fvss::pipeline::tool {
namespace {

struct ExportOptions {
  std::string input;
  std::string format;
  std::string output;
};

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "fvss-db: error: %s\n", message.c_str());
  return code;
}

int run_export(const ExportOptions& options) {
  if (options.format == "glb") {
    if (Status s = export_model_glb(options.input, options.output); !s) return fail(s.error(), 1);
    std::printf("%s: the model as binary glTF\n", options.output.c_str());
    return 0;
  }
  // The glTF export of earlier versions wrote a tileset.json of its own; 3D Tiles replaced it.
  if (options.format == "gltf")
    return fail("--format gltf is now --format 3dtiles (an OGC 3D Tiles 1.1 tileset of .glb tiles)", 2);
  const std::map<std::string, ExportFormat> formats = {
      {"osgb", ExportFormat::kOsgb}, {"flt", ExportFormat::kOpenFlight}, {"3dtiles", ExportFormat::k3dTiles}};
  const auto format = formats.find(options.format);
  if (format == formats.end())
    return fail("--format '" + options.format + "' is not one of osgb, flt, 3dtiles (databases) or glb (models)", 2);
  auto report = export_database(options.input, format->second, options.output);
  if (!report) return fail(report.error(), 1);
  std::printf("%s: %zu tiles, %zu shared models, %zu culture instances, %zu files\n", options.output.c_str(),
              report->tiles, report->models, report->instances, report->files);
  return 0;
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export", "Write a database as OpenSceneGraph (osgb), OpenFlight (flt) or 3D Tiles, or a model as glTF (glb)");
  cmd->add_option("input", options->input, "The database directory (or a model .fvm file for --format glb)")->required();
  cmd->add_option("--format", options->format,
                  "osgb (PagedLOD tree), flt (one file per tile), 3dtiles (OGC 3D Tiles 1.1), glb (a model)")
      ->required();
  cmd->add_option("output", options->output, "A new folder for the exported files (a .glb file for a model)")->required();
  cmd->callback([options, &exit_code] { exit_code = run_export(*options); });
}

}  // namespace fvss::pipeline::tool
