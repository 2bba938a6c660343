// What the client tests share: the St Helens database they export (textures and culture on),
// and running the node scripts of tests/web.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tests/support/process.h"

namespace fvss::test {

// The St Helens database (../shared/data/dem/usgsdem/SainteHelens.dem, its 30 m posts, a city
// on its east flank for culture) built in a scratch folder of the test's own (ctest runs the
// tests as parallel processes; the build takes a second), or nullopt when ../shared is absent.
std::optional<std::filesystem::path> st_helens_database(const std::string& name);

// fvss-db export DB --format FORMAT into a fresh folder named `name`; asserts it succeeded.
std::filesystem::path export_database(const std::filesystem::path& db, const std::string& format, const std::string& name);

// Runs `node tests/web/SCRIPT args...`; an empty optional (with the reason in `why`) when node
// or the packages `make deps` installs are missing.
std::optional<ProcessResult> run_web_script(const std::string& script, const std::vector<std::string>& args,
                                            std::string* why);

}  // namespace fvss::test
