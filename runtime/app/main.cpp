// fvss-fly: the runtime's command-line entry. Parses the command line and runs the viewer or
// a measurement; any failure is one line on stderr with a non-zero exit.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <string>

#include "runtime/app/fdm_command.h"

int main(int argc, char** argv) {
  CLI::App app{"fvss-fly: flies an aircraft over an FVSS terrain database", "fvss-fly"};
  app.set_version_flag("--version", std::string("fvss-fly ") + FVSS_VERSION);
  std::string config_path;
  app.add_option("config", config_path, "Application configuration (JSON)");
  const fvss::app::FdmCommand fdm(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help and --version
    // CLI11 checks requirements before unknown arguments; the unknown one is the real mistake.
    const auto unknown = app.remaining(true);
    std::string why = unknown.empty() ? e.what() : "unknown argument '" + unknown.front() + "'";
    std::replace(why.begin(), why.end(), '\n', ' ');
    std::fprintf(stderr, "fvss-fly: error: %s (see fvss-fly --help)\n", why.c_str());
    return 2;
  }
  if (fdm.selected()) return fdm.run();
  if (config_path.empty()) {
    std::fprintf(stderr, "fvss-fly: error: a configuration file is required (see fvss-fly --help)\n");
    return 2;
  }
  std::fprintf(stderr, "fvss-fly: error: %s: the viewer is not built yet (issue 5)\n", config_path.c_str());
  return 1;
}
