// The small database the viewer's input tests fly over: fvss-db's build of the hills grid
// (tests/support/hills_grid.h) at 3 arc-second posts, 16.6 x 16.7 km, 40 m spacing, without
// culture: the keys need terrain under the aircraft, not trees, whose billboards' overdraw
// costs llvmpipe seconds in some frames.
#pragma once

#include <filesystem>

#include "tests/support/hills_grid.h"

namespace fvss::test {

// Built once per test process (ctest runs every test in its own process, in parallel, so each
// builds its own under a scratch folder named after the test): about 1 s.
const std::filesystem::path& hills_database();

}  // namespace fvss::test
