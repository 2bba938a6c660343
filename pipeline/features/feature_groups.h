// Features that can be worked on apart: groups of boxes that come within a margin of each other
// (transitively), and the groups run on every core. What is done to one group touches nothing of
// another's, so doing the groups in any order on any thread gives the same result.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "pipeline/features/feature_field.h"

namespace fvss::pipeline {

// Indices of `boxes` (in any one unit; an empty box, min above max, belongs to no group) whose
// boxes come within `margin` of each other, transitively: each group ascending, the groups by
// their first index, the same for the same boxes.
std::vector<std::vector<int>> groups_of(const std::vector<FrameBox>& boxes, double margin);

// item(0) .. item(count - 1) on a thread a core, each index once; returns when all are done.
void on_every_core(std::size_t count, const std::function<void(std::size_t)>& item);

}  // namespace fvss::pipeline
