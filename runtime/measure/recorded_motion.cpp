#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <vector>

#include "formats/geo_frame.h"
#include "runtime/measure/aircraft_motion.h"

namespace fvss::measure {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Sample {
  double time_s, north_m, east_m, altitude_m, yaw, pitch, roll;
};

double wrap_pi(double a) { return std::remainder(a, 2 * std::numbers::pi); }

class RecordedMotion final : public AircraftMotion {
 public:
  explicit RecordedMotion(std::vector<Sample> samples) : samples_(std::move(samples)), time_s_(samples_.front().time_s) {}

  void advance(double dt_s) override { time_s_ = std::min(time_s_ + dt_s, samples_.back().time_s); }

  AircraftState state() override {
    while (next_ + 1 < samples_.size() && samples_[next_].time_s < time_s_) ++next_;
    const std::size_t i = next_ == 0 ? 0 : next_ - 1, j = std::min(i + 1, samples_.size() - 1);
    const Sample& a = samples_[i];
    const Sample& b = samples_[j];
    const double span = b.time_s - a.time_s;
    const double f = span > 0 ? std::clamp((time_s_ - a.time_s) / span, 0.0, 1.0) : 0.0;
    const auto mix = [f](double x, double y) { return x + (y - x) * f; };
    AircraftState s;
    s.time_s = time_s_;
    s.position_db = {mix(a.east_m, b.east_m), mix(a.north_m, b.north_m), mix(a.altitude_m, b.altitude_m)};
    s.yaw = wrap_pi(a.yaw + wrap_pi(b.yaw - a.yaw) * f);
    s.pitch = mix(a.pitch, b.pitch);
    s.roll = mix(a.roll, b.roll);
    if (span > 0) {
      s.velocity_db = paging::Vec3{b.east_m - a.east_m, b.north_m - a.north_m, b.altitude_m - a.altitude_m} * (1 / span);
      s.turn_rate = -wrap_pi(b.yaw - a.yaw) / span;  // yaw grows turning right
    }
    return s;
  }

  bool finished() override { return time_s_ >= samples_.back().time_s; }
  std::string problem() override { return ""; }

 private:
  std::vector<Sample> samples_;
  double time_s_;
  std::size_t next_ = 0;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
  return cells;
}

int column_of(const std::vector<std::string>& header, const char* name) {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

}  // namespace

Result<std::unique_ptr<AircraftMotion>> make_recorded_motion(const std::filesystem::path& csv,
                                                             const formats::Manifest& manifest) {
  const std::string name = csv.filename().string();
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line)) return Error{"trajectory " + csv.string() + ": cannot be read"};
  const std::vector<std::string> header = split(line);
  // Geographic columns place a recording on any database of the region; else the frame's own.
  const bool geographic = column_of(header, "latitude_deg") >= 0 && column_of(header, "longitude_deg") >= 0 &&
                          column_of(header, "heading_true_deg") >= 0;
  const std::vector<const char*> needed =
      geographic ? std::vector<const char*>{"time_s", "latitude_deg", "longitude_deg", "altitude_m", "heading_true_deg", "pitch_deg", "roll_deg"}
                 : std::vector<const char*>{"time_s", "north_m", "east_m", "altitude_m", "yaw_deg", "pitch_deg", "roll_deg"};
  int index[7];
  for (int k = 0; k < 7; ++k)
    if ((index[k] = column_of(header, needed[k])) < 0) return Error{"trajectory " + name + ": no column " + needed[k]};
  const formats::GeoFrame frame(manifest.frame);
  std::vector<Sample> samples;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    double v[7];
    for (int k = 0; k < 7; ++k) {
      const std::size_t c = static_cast<std::size_t>(index[k]);
      char* end = nullptr;
      v[k] = c < cells.size() ? std::strtod(cells[c].c_str(), &end) : NAN;
      if (c >= cells.size() || end == cells[c].c_str() || !std::isfinite(v[k]))
        return Error{"trajectory " + name + ": line " + std::to_string(row) + ": " + needed[k] + " is not a number"};
    }
    if (!samples.empty() && !(v[0] > samples.back().time_s))
      return Error{"trajectory " + name + ": line " + std::to_string(row) + ": time_s does not increase"};
    if (geographic) {
      const formats::GeoPoint geo{v[1], v[2]};
      const formats::FramePoint p = frame.forward(geo);
      // A true heading becomes a grid one by subtracting the convergence (geo_frame.h).
      const double yaw = v[4] * kDeg - frame.convergence_rad(geo);
      samples.push_back({v[0], p.y_m, p.x_m, v[3], yaw, v[5] * kDeg, v[6] * kDeg});
    } else {
      samples.push_back({v[0], v[1], v[2], v[3], v[4] * kDeg, v[5] * kDeg, v[6] * kDeg});
    }
  }
  if (samples.size() < 2) return Error{"trajectory " + name + ": fewer than two rows"};
  return std::unique_ptr<AircraftMotion>(new RecordedMotion(std::move(samples)));
}

}  // namespace fvss::measure
