// The colours of the sky and its light for a sun elevation and a visibility: zenith and horizon
// of the sky dome, the fog (the horizon's colour, so distant terrain melts into the sky), the
// sun's diffuse light and the sky's ambient light. A simple day / twilight / night blend tuned
// by eye against photographs of a hazy continental summer sky, not a scattering model.
#pragma once

#include <osg/Vec3>

namespace fvss::scene {

struct SkyColors {
  osg::Vec3 zenith;
  osg::Vec3 horizon;      // also the fog colour and the clear colour
  osg::Vec3 sun_glow;     // added around the sun, fading out towards the horizon
  osg::Vec3 sun_diffuse;  // the directional light's colour (zero once the sun has set)
  osg::Vec3 ambient;
  osg::Vec3 cloud;        // the lit colour of a cloud's top
};

SkyColors sky_colors(double sun_elevation_rad, double visibility_m);

// Exponential-squared fog density for a meteorological optical range: the fog factor
// exp(-(density d)^2) falls to the 5 % contrast threshold (WMO) at d = visibility.
double fog_density_exp2(double visibility_m);

}  // namespace fvss::scene
