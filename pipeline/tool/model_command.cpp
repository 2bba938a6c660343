// fvss-db model: a model file (.fvm) from any format assimp reads, its moving parts named by a
// parts map, or the default Kitty Hawk 500; every optimisation step is measured and printed.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/model/assimp_import.h"
#include "pipeline/model/f16.h"
#include "pipeline/model/kitty_hawk.h"
#include "pipeline/model/model_file.h"
#include "pipeline/model/model_optimiser.h"
#include "pipeline/model/part_map.h"
#include "pipeline/tool/commands.h"

namespace fvss::pipeline::tool {
namespace {

struct ModelOptions {
  std::vector<std::string> files;  // IN OUT, or OUT with --default-aircraft
  std::string parts;
  bool default_aircraft = false;
  std::string parametric;  // kitty_hawk_500 or f16: a generated aircraft instead of IN
  std::string forward, up;
  double scale = 0;
  int max_lods = 4;
  bool quiet = false;
};

int fail(const std::string& message) {
  std::fprintf(stderr, "fvss-db: error: %s\n", message.c_str());
  return 1;
}

Result<SourceModel> source_model(const ModelOptions& options) {
  if (options.default_aircraft || options.parametric == "kitty_hawk_500") return make_kitty_hawk();
  if (options.parametric == "f16") return make_f16();
  if (!options.parametric.empty())
    return Error{"--parametric '" + options.parametric + "' is not one of kitty_hawk_500, f16"};
  PartMap map;
  if (!options.parts.empty()) {
    auto read = read_part_map(options.parts);
    if (!read) return read.take_error();
    map = std::move(*read);
  }
  if (!options.forward.empty()) map.axes.forward = options.forward;
  if (!options.up.empty()) map.axes.up = options.up;
  if (options.scale > 0) map.axes.scale_to_m = options.scale;
  auto model = import_model(options.files[0], map.axes);
  if (!model) return model.take_error();
  if (Status applied = apply_part_map(map, *model, options.files[0]); !applied) return applied.take_error();
  return model;
}

int run_model(const ModelOptions& options) {
  const bool generated = options.default_aircraft || !options.parametric.empty();
  const std::size_t expected = generated ? 1 : 2;
  if (options.files.size() != expected)
    return fail(generated ? "model --default-aircraft or --parametric takes one argument, the output file"
                                         : "model takes an input model and an output file (or --default-aircraft OUT)");
  if (options.max_lods < 1 || options.max_lods > 8) return fail("--max-lods must be 1..8");
  auto source = source_model(options);
  if (!source) return fail(source.error());
  OptimiseOptions optimise;
  optimise.lod.max_levels = options.max_lods;
  auto optimised = optimise_model(*source, optimise);
  if (!optimised) return fail(optimised.error());
  const std::string& output = options.files.back();
  if (Status written = write_model_file(output, optimised->model); !written) return fail(written.error());
  if (!options.quiet) {
    std::printf("%s: %zu nodes, %zu moving parts, %zu materials, %zu textures\n", output.c_str(),
                optimised->model.nodes.size(),
                static_cast<std::size_t>(std::count_if(optimised->model.nodes.begin(), optimised->model.nodes.end(),
                                                       [](const formats::ModelNode& n) {
                                                         return n.motion.channel != formats::PartChannel::kNone;
                                                       })),
                optimised->model.materials.size(), optimised->model.textures.size());
    std::printf("%s", format_report(*optimised).c_str());
  }
  return 0;
}

}  // namespace

void add_model_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ModelOptions>();
  CLI::App* cmd = app.add_subcommand(
      "model", "Make a model file (.fvm) from any model assimp reads, or the default Kitty Hawk 500");
  cmd->add_option("files", options->files, "IN OUT (or OUT with --default-aircraft)")->required();
  cmd->add_option("--parts", options->parts, "JSON map of the model's node names to its moving parts");
  cmd->add_flag("--default-aircraft", options->default_aircraft, "Write the parametric Kitty Hawk 500");
  cmd->add_option("--parametric", options->parametric, "Write a generated aircraft: kitty_hawk_500 or f16");
  cmd->add_option("--forward", options->forward, "The source's forward axis (+x, -x, +y, ...; default +z as glTF)");
  cmd->add_option("--up", options->up, "The source's up axis (default +y as glTF)");
  cmd->add_option("--scale", options->scale, "Metres per source unit (default 1)");
  cmd->add_option("--max-lods", options->max_lods, "Levels of detail, including the full one (1..8, default 4)");
  cmd->add_flag("--quiet", options->quiet, "Print nothing on success");
  cmd->callback([options, &exit_code] { exit_code = run_model(*options); });
}

}  // namespace fvss::pipeline::tool
