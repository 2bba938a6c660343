// Where the database frame sits on the Earth, for clients that draw on the globe (3D Tiles):
// frame positions to Earth-centred, Earth-fixed WGS-84 (ECEF) through PROJ with the frame's
// own definition (a local transverse Mercator, or a source's shifted projection with its datum
// shift), so every exported vertex is placed exactly, not through one tangent plane; and the
// east-north-up axes in which a tile's vertices are written relative to its centre.
//
// Heights: the frame's z is the sources' height above mean sea level; globes want heights above
// the WGS-84 ellipsoid, which differ by the geoid undulation N (-20 m at St Helens, +100 m to
// -105 m worldwide). EGM96 (PROJ's egm96_15.gtx grid, Debian's proj-data) stands for mean sea
// level: h = z + N. Sources on another vertical datum (NAVD88, a national one) differ from EGM96
// by about a metre. The horizontal operation is the 2-D one the build placed the frame with, so
// the datum shift is the same (a 3-D request may make PROJ choose another one, 7 m away for
// NAD27).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "formats/manifest.h"
#include "formats/result.h"

class OGRCoordinateTransformation;

namespace fvss::pipeline {

using Vec3d = std::array<double, 3>;

// WGS-84 geodetic (degrees, metres above the ellipsoid) to ECEF metres (NIMA TR8350.2, 4-14).
Vec3d ecef_of_geodetic(double latitude_deg, double longitude_deg, double height_m);

// A right-handed east-north-up frame at a point: columns east, north, up (unit ECEF vectors).
struct TangentFrame {
  Vec3d origin_ecef{};
  std::array<Vec3d, 3> axes{};  // east, north, up
  Vec3d to_local(const Vec3d& ecef) const;  // ECEF to (east, north, up) metres from the origin
  Vec3d direction_to_local(const Vec3d& ecef_direction) const;
};

TangentFrame tangent_frame(double latitude_deg, double longitude_deg, double height_m);

class GlobePlacement {
 public:
  // Fails when the frame is not a valid CRS or the EGM96 grid is not installed.
  static Result<GlobePlacement> create(const formats::Frame& frame);
  GlobePlacement(GlobePlacement&&) noexcept;
  GlobePlacement& operator=(GlobePlacement&&) noexcept;
  ~GlobePlacement();

  // Frame points (x east, y north, z up, metres) to geodetic (longitude, latitude degrees;
  // height above the ellipsoid, metres), in place. Fails with one line when PROJ cannot place
  // a point.
  Status to_geodetic(std::vector<Vec3d>& points) const;
  // The same, then to ECEF.
  Status to_ecef(std::vector<Vec3d>& points) const;

 private:
  GlobePlacement(std::unique_ptr<OGRCoordinateTransformation> horizontal,
                 std::unique_ptr<OGRCoordinateTransformation> vertical);
  std::unique_ptr<OGRCoordinateTransformation> to_wgs84_;         // frame x, y to longitude, latitude
  std::unique_ptr<OGRCoordinateTransformation> to_ellipsoidal_;   // EGM96 heights to WGS-84 ellipsoidal
};

}  // namespace fvss::pipeline
