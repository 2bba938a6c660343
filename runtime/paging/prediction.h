// Where the aircraft will be: cameras along its path extrapolated from its state now, for the
// predictive pager to prefetch what they will see. The path keeps the current turn rate (a
// coordinated turn holds it; straight flight is a rate of zero) and the climb rate.
#pragma once

#include <vector>

#include "runtime/paging/geometry.h"
#include "runtime/paging/view.h"

namespace fvss::paging {

// `samples` cameras at horizon_s * i / samples, i = 1..samples: the current camera moved along the
// path and yawed with it. velocity_m_s is in the database frame; turn_rate_rad_s about +z (up),
// positive turning left (counter-clockwise seen from above).
std::vector<ViewCamera> predict_cameras(const ViewCamera& now, const Vec3& velocity_m_s, double turn_rate_rad_s,
                                        double horizon_s, int samples);

}  // namespace fvss::paging
