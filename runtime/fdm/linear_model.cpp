#include "runtime/fdm/linear_model.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "runtime/fdm/rotation.h"

namespace fvss::fdm {
namespace {

using LinearVector = Eigen::Matrix<double, kLinearStates, 1>;
enum { kU, kV, kW, kP, kQ, kR, kPhi, kTheta, kPsi, kNorth, kEast, kAltitude, kEngine };

StateVector to_state(const LinearVector& e) {
  StateVector x = StateVector::Zero();
  const Eigen::Quaterniond q = quaternion_from_euler({e[kPsi], e[kTheta], e[kPhi]});
  position(x) << e[kNorth], e[kEast], -e[kAltitude];
  velocity(x) = q * Eigen::Vector3d(e[kU], e[kV], e[kW]);
  set_attitude(x, q);
  omega(x) << e[kP], e[kQ], e[kR];
  x[state_index::kEngineSpeed] = e[kEngine];
  return x;
}

LinearVector rates(FlightModel& model, const StepInputs& in, const LinearVector& e) {
  const StateVector x = to_state(e);
  StateVector dx;
  model.derivatives(0.0, x, in, dx, nullptr);
  const Eigen::Quaterniond q = attitude_quaternion(x);
  const Eigen::Vector3d v_body(e[kU], e[kV], e[kW]), w(e[kP], e[kQ], e[kR]);
  const Eigen::Vector3d a_body = q.conjugate() * Eigen::Vector3d(dx.segment<3>(state_index::kVelocity)) - w.cross(v_body);
  const double sp = std::sin(e[kPhi]), cp = std::cos(e[kPhi]), ct = std::cos(e[kTheta]), tt = std::tan(e[kTheta]);
  LinearVector r;
  r << a_body, dx.segment<3>(state_index::kOmega), e[kP] + tt * (e[kQ] * sp + e[kR] * cp), e[kQ] * cp - e[kR] * sp,
      (e[kQ] * sp + e[kR] * cp) / ct, velocity(x).x(), velocity(x).y(), -velocity(x).z(), dx[state_index::kEngineSpeed];
  return r;
}

}  // namespace

LinearMatrix linearize(FlightModel& model, const TrimResult& t) {
  const StateVector& x = t.state;
  const Eigen::Quaterniond q = attitude_quaternion(x);
  const EulerAngles euler = euler_from_quaternion(q);
  LinearVector e;
  e << q.conjugate() * Eigen::Vector3d(velocity(x)), omega(x), euler.roll, euler.pitch, euler.yaw, x[0], x[1], -x[2],
      x[state_index::kEngineSpeed];
  LinearMatrix a;
  for (int j = 0; j < kLinearStates; ++j) {
    // Steps where rounding (1e-16 relative) and curvature errors balance: ~1e-5 of the scale.
    const double h = j <= kW ? 1e-4 : j <= kR ? 1e-6 : j <= kPsi ? 1e-6 : j <= kAltitude ? 1e-2 : 1e-3;
    LinearVector plus = e, minus = e;
    plus[j] += h;
    minus[j] -= h;
    a.col(j) = (rates(model, t.inputs, plus) - rates(model, t.inputs, minus)) / (2 * h);
  }
  return a;
}

Mode mode_of(std::complex<double> l) {
  Mode m;
  m.eigenvalue = l;
  m.natural_frequency = std::abs(l);
  m.damping_ratio = m.natural_frequency > 0 ? -l.real() / m.natural_frequency : 0.0;
  m.period = std::abs(l.imag()) > 0 ? 2 * M_PI / std::abs(l.imag()) : 0.0;
  return m;
}

Result<FlightModes> flight_modes(const LinearMatrix& a, const TrimResult& t, double chord, double span) {
  Eigen::EigenSolver<LinearMatrix> solver(a);
  if (solver.info() != Eigen::Success) return Error{"the eigenvalue solver did not converge"};
  FlightModes modes;
  const double v = std::max(velocity(t.state).norm(), 1.0);
  std::vector<std::complex<double>> longitudinal, lateral;
  // eigenvectors() computes and returns a matrix: held here, not as a block of a temporary
  // (`auto` would keep an Eigen expression into a matrix gone at the end of its statement).
  const Eigen::MatrixXcd vectors = solver.eigenvectors();
  for (int i = 0; i < kLinearStates; ++i) {
    const std::complex<double> l = solver.eigenvalues()[i];
    modes.eigenvalues.push_back(l);
    if (!(l.imag() > 1e-9)) continue;
    const Eigen::VectorXcd vec = vectors.col(i);
    // Non-dimensional participation: speeds by V, rates by the reference length over 2V.
    const double lon = std::norm(vec[kU] / v) + std::norm(vec[kW] / v) + std::norm(vec[kQ] * chord / (2 * v)) +
                       std::norm(vec[kTheta]);
    const double lat = std::norm(vec[kV] / v) + std::norm(vec[kP] * span / (2 * v)) +
                       std::norm(vec[kR] * span / (2 * v)) + std::norm(vec[kPhi]);
    (lon > lat ? longitudinal : lateral).push_back(l);
  }
  auto by_frequency = [](std::complex<double> x, std::complex<double> y) { return std::abs(x) < std::abs(y); };
  if (longitudinal.size() < 2) return Error{"no short-period and phugoid pair: the trim is not a stable flight"};
  std::sort(longitudinal.begin(), longitudinal.end(), by_frequency);
  modes.phugoid = mode_of(longitudinal.front());
  modes.short_period = mode_of(longitudinal.back());
  if (!lateral.empty()) modes.dutch_roll = mode_of(*std::max_element(lateral.begin(), lateral.end(), by_frequency));
  return modes;
}

std::vector<std::complex<double>> fit_exponentials(const std::vector<double>& y, double dt, int order) {
  const int n = static_cast<int>(y.size());
  if (order < 1 || n < 2 * order + 1) return {};
  // y[k] = sum_j c_j y[k - j]: an overdetermined linear system for the c_j.
  Eigen::MatrixXd m(n - order, order);
  Eigen::VectorXd rhs(n - order);
  for (int k = order; k < n; ++k) {
    rhs[k - order] = y[k];
    for (int j = 1; j <= order; ++j) m(k - order, j - 1) = y[k - j];
  }
  const Eigen::VectorXd c = m.colPivHouseholderQr().solve(rhs);
  // Roots of z^order - c1 z^(order-1) - ... - c_order: eigenvalues of the companion matrix.
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(order, order);
  companion.row(0) = c.transpose();
  for (int i = 1; i < order; ++i) companion(i, i - 1) = 1;
  const Eigen::VectorXcd z = companion.eigenvalues();
  std::vector<std::complex<double>> out;
  for (int i = 0; i < order; ++i) out.push_back(std::log(z[i]) / dt);
  return out;
}

}  // namespace fvss::fdm
