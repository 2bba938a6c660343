#include "runtime/flight/control_inputs.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace fvss::flight {
namespace {

bool parse_number(const std::string& text, double& out) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(out);
}

}  // namespace

Result<ControlInput> parse_control_input(const std::string& spec) {
  const std::string what = "--input '" + spec + "': ";
  const auto eq = spec.find('=');
  if (eq == std::string::npos) return Error{what + "expected AXIS=SHAPE,START,DURATION,AMPLITUDE"};
  ControlInput in;
  const std::string axis = spec.substr(0, eq);
  if (axis == "elevator") in.axis = ControlAxis::kElevator;
  else if (axis == "aileron") in.axis = ControlAxis::kAileron;
  else if (axis == "rudder") in.axis = ControlAxis::kRudder;
  else if (axis == "throttle") in.axis = ControlAxis::kThrottle;
  else return Error{what + "axis '" + axis + "' is not one of elevator, aileron, rudder, throttle"};
  std::vector<std::string> fields;
  std::stringstream s(spec.substr(eq + 1));
  for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
  if (fields.size() != 4) return Error{what + "expected SHAPE,START,DURATION,AMPLITUDE after '='"};
  if (fields[0] == "step") in.shape = InputShape::kStep;
  else if (fields[0] == "pulse") in.shape = InputShape::kPulse;
  else if (fields[0] == "doublet") in.shape = InputShape::kDoublet;
  else if (fields[0] == "3211") in.shape = InputShape::k3211;
  else return Error{what + "shape '" + fields[0] + "' is not one of step, pulse, doublet, 3211"};
  if (!parse_number(fields[1], in.start) || !parse_number(fields[2], in.duration) || !parse_number(fields[3], in.amplitude))
    return Error{what + "START, DURATION and AMPLITUDE must be numbers"};
  if (in.start < 0) return Error{what + "START must not be negative"};
  if (in.shape != InputShape::kStep && !(in.duration > 0)) return Error{what + "DURATION must be positive"};
  if (std::abs(in.amplitude) > 1) return Error{what + "AMPLITUDE is a fraction of full control, within [-1, 1]"};
  return in;
}

double input_offset(const ControlInput& in, double t) {
  const double u = t - in.start;
  if (u < 0) return 0;
  if (in.shape == InputShape::kStep) return in.amplitude;
  if (u >= in.duration) return 0;
  const double f = u / in.duration;
  switch (in.shape) {
    case InputShape::kPulse: return in.amplitude;
    case InputShape::kDoublet: return f < 0.5 ? in.amplitude : -in.amplitude;
    case InputShape::k3211: {
      const double k = f * 7;
      return k < 3 ? in.amplitude : k < 5 ? -in.amplitude : k < 6 ? in.amplitude : -in.amplitude;
    }
    case InputShape::kStep: break;
  }
  return 0;
}

fdm::Controls apply_inputs(const std::vector<ControlInput>& inputs, double t, const fdm::Controls& base) {
  fdm::Controls c = base;
  for (const ControlInput& in : inputs) {
    const double d = input_offset(in, t);
    switch (in.axis) {
      case ControlAxis::kElevator: c.elevator += d; break;
      case ControlAxis::kAileron: c.aileron += d; break;
      case ControlAxis::kRudder: c.rudder += d; break;
      case ControlAxis::kThrottle: c.throttle += d; break;
    }
  }
  return c;
}

}  // namespace fvss::flight
