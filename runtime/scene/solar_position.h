// Where the sun is in the sky for a place and an instant: the sun light and the sky's colours
// follow it. J. Meeus, "Astronomical Algorithms" (2nd ed., 1998), ch. 25 (the Sun's apparent
// position, low accuracy: 0.01 deg) and ch. 12 (sidereal time); good to about 0.02 deg in
// elevation and azimuth between 1950 and 2050, far below what a sky or a shadow shows.
// Atmospheric refraction is not applied (half a degree at the horizon, nothing above 10 deg).
#pragma once

namespace fvss::scene {

struct SolarPosition {
  double elevation = 0;    // rad above the horizon (negative at night)
  double azimuth = 0;      // rad from true north, clockwise (east = pi/2)
  double declination = 0;  // rad
};

SolarPosition solar_position(double unix_time_s, double latitude_deg, double longitude_deg);

}  // namespace fvss::scene
