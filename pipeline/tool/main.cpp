// fvss-db: the pipeline's command-line tool. Parses the command line, runs one subcommand,
// and turns any failure into one line on stderr with a non-zero exit.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <string>

#include "pipeline/tool/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"fvss-db: builds, inspects and checks FVSS terrain databases", "fvss-db"};
  app.set_version_flag("--version", std::string("fvss-db ") + FVSS_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;
  fvss::pipeline::tool::add_convert_command(app, exit_code);
  fvss::pipeline::tool::add_probe_command(app, exit_code);
  fvss::pipeline::tool::add_synth_command(app, exit_code);
  fvss::pipeline::tool::add_build_command(app, exit_code);
  fvss::pipeline::tool::add_info_command(app, exit_code);
  fvss::pipeline::tool::add_check_command(app, exit_code);
  fvss::pipeline::tool::add_model_command(app, exit_code);
  fvss::pipeline::tool::add_export_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help and --version
    // CLI11 checks requirements before unknown arguments; the unknown one is the real mistake.
    const auto unknown = app.remaining(true);
    std::string why = unknown.empty() ? e.what() : "unknown argument '" + unknown.front() + "'";
    std::replace(why.begin(), why.end(), '\n', ' ');
    std::fprintf(stderr, "fvss-db: error: %s (see fvss-db --help)\n", why.c_str());
    return 2;
  }
  return exit_code;
}
