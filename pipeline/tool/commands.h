// The subcommands of fvss-db, listed explicitly (no static registration). Each adds itself to
// the application and, when chosen, stores its exit status in `exit_code`.
#pragma once

#include <CLI/CLI.hpp>

namespace fvss::pipeline::tool {

void add_convert_command(CLI::App& app, int& exit_code);
void add_probe_command(CLI::App& app, int& exit_code);
void add_synth_command(CLI::App& app, int& exit_code);
void add_build_command(CLI::App& app, int& exit_code);
void add_info_command(CLI::App& app, int& exit_code);
void add_check_command(CLI::App& app, int& exit_code);
void add_model_command(CLI::App& app, int& exit_code);
void add_export_command(CLI::App& app, int& exit_code);

}  // namespace fvss::pipeline::tool
