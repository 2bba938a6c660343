#include "formats/geo_frame.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace fvss::formats {

namespace {

// WGS-84 (NIMA TR8350.2): semi-major axis and flattening.
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2 - kF);
constexpr double kN = kF / (2 - kF);  // third flattening
constexpr double kN2 = kN * kN, kN3 = kN2 * kN, kN4 = kN3 * kN, kN5 = kN4 * kN, kN6 = kN5 * kN;
constexpr double kDegToRad = std::numbers::pi / 180;

// Rectifying radius, Karney (2011) eq. (14): A = a / (1 + n) (1 + n^2/4 + n^4/64 + n^6/256).
constexpr double kRectifyingRadius = kA / (1 + kN) * (1 + kN2 / 4 + kN4 / 64 + kN6 / 256);

// Karney (2011) eq. (35): Krueger's alpha, conformal sphere -> ellipsoid.
constexpr double kAlpha[6] = {
    kN / 2 - 2 * kN2 / 3 + 5 * kN3 / 16 + 41 * kN4 / 180 - 127 * kN5 / 288 + 7891 * kN6 / 37800,
    13 * kN2 / 48 - 3 * kN3 / 5 + 557 * kN4 / 1440 + 281 * kN5 / 630 - 1983433 * kN6 / 1935360,
    61 * kN3 / 240 - 103 * kN4 / 140 + 15061 * kN5 / 26880 + 167603 * kN6 / 181440,
    49561 * kN4 / 161280 - 179 * kN5 / 168 + 6601661 * kN6 / 7257600,
    34729 * kN5 / 80640 - 3418889 * kN6 / 1995840,
    212378941 * kN6 / 319334400,
};

// Karney (2011) eq. (36): Krueger's beta, the inverse series.
constexpr double kBeta[6] = {
    kN / 2 - 2 * kN2 / 3 + 37 * kN3 / 96 - kN4 / 360 - 81 * kN5 / 512 + 96199 * kN6 / 604800,
    kN2 / 48 + kN3 / 15 - 437 * kN4 / 1440 + 46 * kN5 / 105 - 1118711 * kN6 / 3870720,
    17 * kN3 / 480 - 37 * kN4 / 840 - 209 * kN5 / 4480 + 5569 * kN6 / 90720,
    4397 * kN4 / 161280 - 11 * kN5 / 504 - 830251 * kN6 / 7257600,
    4583 * kN5 / 161280 - 108847 * kN6 / 3991680,
    20648693 * kN6 / 638668800,
};

// Longitude difference folded into [-180, 180).
double wrap_deg(double degrees) { return degrees - 360 * std::floor((degrees + 180) / 360); }

// tan of the conformal latitude from tan of the geodetic one, Karney (2011) eqs. (7)-(9).
double conformal_tau(double tau) {
  const double e = std::sqrt(kE2);
  const double sigma = std::sinh(e * std::atanh(e * tau / std::hypot(1.0, tau)));
  return tau * std::hypot(1.0, sigma) - sigma * std::hypot(1.0, tau);
}

// Inverse of conformal_tau by Newton's method, Karney (2011) eqs. (19)-(21); converges to
// machine precision in 2-3 steps from tau' itself.
double geodetic_tau(double tau_prime) {
  double tau = tau_prime;
  for (int i = 0; i < 8; ++i) {
    const double tp = conformal_tau(tau);
    const double slope = (1 - kE2) * std::hypot(1.0, tp) * std::hypot(1.0, tau) / (1 + (1 - kE2) * tau * tau);
    const double step = (tau_prime - tp) / slope;
    tau += step;
    if (std::abs(step) <= 1e-15 * std::max(1.0, std::abs(tau))) break;
  }
  return tau;
}

}  // namespace

GeoFrame::GeoFrame(double origin_latitude_deg, double origin_longitude_deg)
    : origin_latitude_deg_(origin_latitude_deg), origin_longitude_deg_(origin_longitude_deg) {
  assert(std::abs(origin_latitude_deg) <= 90);
  northing_of_origin_m_ = kRectifyingRadius * xi_eta({origin_latitude_deg, origin_longitude_deg})[0];
}

GeoFrame::GeoFrame(const Frame& frame) : GeoFrame(frame.origin_latitude_deg, frame.origin_longitude_deg) {
  rotation_rad_ = frame.grid_rotation_deg * kDegToRad;
  cos_rotation_ = std::cos(rotation_rad_);
  sin_rotation_ = std::sin(rotation_rad_);
  scale_ = frame.grid_scale;
}

GeoFrame::Conformal GeoFrame::conformal(const GeoPoint& point) const {
  assert(std::abs(point.latitude_deg) <= 90);
  Conformal c;
  c.lambda = wrap_deg(point.longitude_deg - origin_longitude_deg_) * kDegToRad;
  assert(std::abs(c.lambda) <= std::numbers::pi / 2);
  // tan(90 deg) is finite but huge in doubles; the formulas below stay exact in that limit.
  c.tau_prime = conformal_tau(std::tan(point.latitude_deg * kDegToRad));
  const double cos_lambda = std::cos(c.lambda);
  c.xi_prime = std::atan2(c.tau_prime, cos_lambda);
  c.eta_prime = std::asinh(std::sin(c.lambda) / std::hypot(c.tau_prime, cos_lambda));
  return c;
}

std::array<double, 2> GeoFrame::xi_eta(const GeoPoint& point) const {
  const Conformal c = conformal(point);
  double xi = c.xi_prime, eta = c.eta_prime;
  for (int j = 1; j <= 6; ++j) {
    xi += kAlpha[j - 1] * std::sin(2 * j * c.xi_prime) * std::cosh(2 * j * c.eta_prime);
    eta += kAlpha[j - 1] * std::cos(2 * j * c.xi_prime) * std::sinh(2 * j * c.eta_prime);
  }
  return {xi, eta};
}

FramePoint GeoFrame::forward(const GeoPoint& point) const {
  const auto [xi, eta] = xi_eta(point);
  const double x = kRectifyingRadius * eta, y = kRectifyingRadius * xi - northing_of_origin_m_;
  // frame = R(-rotation) tm / scale
  return {(cos_rotation_ * x + sin_rotation_ * y) / scale_, (-sin_rotation_ * x + cos_rotation_ * y) / scale_};
}

GeoPoint GeoFrame::inverse(const FramePoint& point) const {
  // tm = scale R(rotation) frame
  const double x = scale_ * (cos_rotation_ * point.x_m - sin_rotation_ * point.y_m);
  const double y = scale_ * (sin_rotation_ * point.x_m + cos_rotation_ * point.y_m);
  const double xi = (y + northing_of_origin_m_) / kRectifyingRadius;
  const double eta = x / kRectifyingRadius;
  double xi_prime = xi, eta_prime = eta;
  for (int j = 1; j <= 6; ++j) {
    xi_prime -= kBeta[j - 1] * std::sin(2 * j * xi) * std::cosh(2 * j * eta);
    eta_prime -= kBeta[j - 1] * std::cos(2 * j * xi) * std::sinh(2 * j * eta);
  }
  const double tau_prime = std::sin(xi_prime) / std::hypot(std::sinh(eta_prime), std::cos(xi_prime));
  const double lambda = std::atan2(std::sinh(eta_prime), std::cos(xi_prime));
  const double latitude_deg = std::atan(geodetic_tau(tau_prime)) / kDegToRad;
  return {latitude_deg, wrap_deg(origin_longitude_deg_ + lambda / kDegToRad)};
}

double GeoFrame::convergence_rad(const GeoPoint& point) const {
  // Karney (2011) eqs. (12)-(13): the sphere's convergence plus the series' own rotation,
  // arg of d(zeta)/d(zeta') = p - i q.
  const Conformal c = conformal(point);
  const double gamma_sphere = std::atan2(c.tau_prime * std::tan(c.lambda), std::hypot(1.0, c.tau_prime));
  double p = 1, q = 0;
  for (int j = 1; j <= 6; ++j) {
    p += 2 * j * kAlpha[j - 1] * std::cos(2 * j * c.xi_prime) * std::cosh(2 * j * c.eta_prime);
    q += 2 * j * kAlpha[j - 1] * std::sin(2 * j * c.xi_prime) * std::sinh(2 * j * c.eta_prime);
  }
  // The frame's grid north is turned by -rotation from the local transverse Mercator's.
  return gamma_sphere + std::atan2(q, p) - rotation_rad_;
}

}  // namespace fvss::formats
