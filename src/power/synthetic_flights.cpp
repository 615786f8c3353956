#include "arena/power/synthetic_flights.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "arena/core/error.hpp"

namespace arena {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 fromAngles(double polar_deg, double azimuth_deg) {
  const double t = polar_deg * kPi / 180.0, p = azimuth_deg * kPi / 180.0;
  // Exact zeros and ones at the grid's right angles, so that the axes are exactly axes.
  const auto s = [](double a) { return std::fabs(std::sin(a)) < 1e-15 ? 0.0 : std::sin(a); };
  const auto c = [](double a) { return std::fabs(std::cos(a)) < 1e-15 ? 0.0 : std::cos(a); };
  return Vec3(s(t) * c(p), s(t) * s(p), c(t));
}

}  // namespace

double RotaryWingModel::horizontalPower(double V) const {
  const double v0 = hover_induced_velocity;
  const double V2 = V * V;
  const double induced = std::sqrt(std::max(0.0, std::sqrt(1.0 + V2 * V2 / (4.0 * v0 * v0 * v0 * v0)) - V2 / (2.0 * v0 * v0)));
  return blade_profile_power * (1.0 + 3.0 * V2 / (tip_speed * tip_speed)) + induced_power * induced +
         0.5 * fuselage_drag_ratio * air_density * rotor_solidity * rotor_disc_area * V2 * V;
}

double RotaryWingModel::verticalPowerChange(double vz) const {
  const double x = vz / (2.0 * hover_induced_velocity);
  const double ideal = induced_power * (x + std::sqrt(x * x + 1.0) - 1.0);
  return vz >= 0.0 ? ideal : descent_recovery * ideal;
}

double RotaryWingModel::steadyPower(const Vec3& v) const {
  return horizontalPower(std::hypot(v.x(), v.y())) + verticalPowerChange(v.z());
}

double RotaryWingModel::power(const Vec3& velocity, const Vec3& acceleration) const {
  return std::max(1.0, steadyPower(velocity) + mass_kg * acceleration.dot(velocity));
}

GaussianNoise::GaussianNoise(std::uint64_t seed) : engine_(seed) {}

double GaussianNoise::operator()(double sigma) {
  if (has_spare_) {
    has_spare_ = false;
    return sigma * spare_;
  }
  // Two uniforms in (0, 1] from the top 53 bits of the engine (portable), then Box–Muller.
  const auto uniform = [this]() { return (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53; };
  const double u1 = uniform(), u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * kPi * u2);
  has_spare_ = true;
  return sigma * r * std::cos(2.0 * kPi * u2);
}

std::vector<Vec3> paperDirections() {
  std::vector<Vec3> dirs;
  const double grid[5] = {0.0, 22.5, 45.0, 67.5, 90.0};
  for (double polar : grid) {
    for (double azimuth : grid) {
      if (polar == 0.0 && azimuth > 0.0) continue;  // the pole once
      const Vec3 d = fromAngles(polar, azimuth);
      dirs.push_back(d);
      dirs.push_back(Vec3(0.0, 0.0, 0.0) - d);  // no negative zeros
    }
  }
  return dirs;
}

std::vector<Vec3> sphereDirections() {
  std::vector<Vec3> dirs = {Vec3(0, 0, 1), Vec3(0, 0, -1)};
  for (int ring = 1; ring <= 7; ++ring)
    for (int k = 0; k < 16; ++k) dirs.push_back(fromAngles(22.5 * ring, 22.5 * k));
  return dirs;
}

std::string directionLabel(const Vec3& direction) {
  const double n = direction.norm();
  if (!(n > 0.0)) return "hover";
  const Vec3 v = direction / n;
  static const char* axes[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  for (int a = 0; a < 3; ++a)
    if (std::fabs(std::fabs(v[a]) - 1.0) < 1e-12) return axes[2 * a + (v[a] > 0 ? 0 : 1)];
  double elevation = std::asin(std::max(-1.0, std::min(1.0, v.z()))) * 180.0 / kPi;
  double azimuth = std::atan2(v.y(), v.x()) * 180.0 / kPi;
  if (azimuth < 0.0) azimuth += 360.0;
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), "el%+.1f az%.1f", elevation, azimuth);
  return buffer;
}

std::vector<std::string> syntheticPresetNames() { return {"paper42", "speeds"}; }

SyntheticProtocol syntheticPreset(const std::string& name) {
  SyntheticProtocol p;
  if (name == "paper42") return p;
  if (name == "speeds") {
    p.directions = sphereDirections();
    p.speeds = {1, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20};
    p.hover_flights = 1;
    return p;
  }
  std::string names;
  for (const auto& n : syntheticPresetNames()) names += (names.empty() ? "" : ", ") + n;
  throw InvalidInput("preset = \"" + name + "\": unknown synthetic preset (known: " + names + ")");
}

std::vector<SteadyFlight> synthesizeSteadyFlights(const RotaryWingModel& model, const SyntheticProtocol& protocol) {
  require(std::isfinite(protocol.noise) && protocol.noise >= 0.0, "noise", protocol.noise, "must be >= 0 W");
  require(std::isfinite(protocol.duration) && protocol.duration > 0.0, "duration", protocol.duration,
          "must be positive");
  for (double s : protocol.speeds) require(std::isfinite(s) && s > 0.0, "speeds", s, "must be positive");
  GaussianNoise noise(protocol.seed);
  const auto measured = [&](double truth) {
    for (;;) {
      const double p = truth + noise(protocol.noise);
      if (p > 0.0) return p;
    }
  };
  std::vector<SteadyFlight> flights;
  for (double speed : protocol.speeds) {
    for (const Vec3& d : protocol.directions) {
      SteadyFlight f;
      f.velocity = speed * d.normalized();
      f.power = measured(model.steadyPower(f.velocity));
      f.duration = protocol.duration;
      f.label = directionLabel(d);
      if (protocol.speeds.size() > 1) {
        char buffer[32];
        std::snprintf(buffer, sizeof(buffer), " @%g", speed);
        f.label += buffer;
      }
      flights.push_back(f);
    }
  }
  for (int i = 0; i < protocol.hover_flights; ++i) {
    SteadyFlight f;
    f.power = measured(model.steadyPower(Vec3::Zero()));
    f.duration = protocol.duration;
    f.label = "hover";
    flights.push_back(f);
  }
  return flights;
}

std::vector<VelocityKeyframe> protocolKeyframes(const SyntheticProtocol& protocol, double acceleration,
                                                double hover_time) {
  require(std::isfinite(acceleration) && acceleration > 0.0, "acceleration", acceleration, "must be positive");
  require(std::isfinite(hover_time) && hover_time >= 0.0, "hover_time", hover_time, "must be >= 0");
  std::vector<VelocityKeyframe> k;
  double t = 0.0;
  k.push_back({t, Vec3::Zero()});
  t += std::max(hover_time, protocol.hover_flights > 0 ? protocol.duration + 2.0 : 0.0);
  k.push_back({t, Vec3::Zero()});
  for (double speed : protocol.speeds) {
    for (const Vec3& d : protocol.directions) {
      const Vec3 v = speed * d.normalized();
      const double ramp = speed / acceleration;
      t += ramp;
      k.push_back({t, v});
      t += protocol.duration;
      k.push_back({t, v});
      t += ramp;
      k.push_back({t, Vec3::Zero()});
      t += hover_time;
      k.push_back({t, Vec3::Zero()});
    }
  }
  return k;
}

std::vector<VelocityKeyframe> inspectionKeyframes() {
  // Each leg: a ramp of `ramp` s to velocity v, then `hold` s at v.
  struct Leg {
    double ramp, hold;
    Vec3 v;
  };
  const double r = std::sqrt(0.5);
  const std::vector<Leg> legs = {
      {1.0, 8.0, {0, 0, 2}},           // climb
      {1.0, 15.0, {2, 0, 0}},          // traverse along a conductor
      {1.0, 6.0, {2 * r, 2 * r, 0}},   // turn away
      {1.0, 10.0, {0, 2, 0}},          // lateral
      {1.0, 6.0, {1.6, 0, -1.2}},      // diagonal descent
      {1.0, 8.0, {-2 * r, 0, 2 * r}},  // diagonal climb back
      {1.0, 12.0, {-2, 0, 0}},         // return
      {1.0, 6.0, {0, -1.2, -1.6}},     // descending sideways
      {1.0, 6.0, {0, 0, -2}},          // descent
      {1.0, 3.0, {0, 0, 0}},           // stop and hover
  };
  std::vector<VelocityKeyframe> k;
  double t = 0.0;
  k.push_back({t, Vec3::Zero()});
  t += 3.0;
  k.push_back({t, Vec3::Zero()});
  for (const auto& leg : legs) {
    t += leg.ramp;
    k.push_back({t, leg.v});
    t += leg.hold;
    k.push_back({t, leg.v});
  }
  return k;
}

SyntheticLog synthesizeFlightLog(const RotaryWingModel& model, const std::vector<VelocityKeyframe>& keyframes,
                                 double rate_hz, double power_noise, double velocity_noise, std::uint64_t seed) {
  require(keyframes.size() >= 2, "keyframes", keyframes.size(), "needs at least two keyframes");
  require(std::isfinite(rate_hz) && rate_hz > 0.0, "rate", rate_hz, "must be a positive sampling rate in Hz");
  require(std::isfinite(power_noise) && power_noise >= 0.0, "power noise", power_noise, "must be >= 0 W");
  require(std::isfinite(velocity_noise) && velocity_noise >= 0.0, "velocity noise", velocity_noise,
          "must be >= 0 m/s");
  for (std::size_t i = 1; i < keyframes.size(); ++i)
    require(keyframes[i].t >= keyframes[i - 1].t, "keyframes.t", keyframes[i].t, "must not decrease");
  GaussianNoise noise(seed);
  SyntheticLog out;
  out.log.source = "synthetic";
  const double t_end = keyframes.back().t;
  const double dt = 1.0 / rate_hz;
  double energy = 0.0;
  std::size_t seg = 0;
  for (long i = 0;; ++i) {
    const double t = keyframes.front().t + static_cast<double>(i) * dt;
    if (t > t_end + 1e-9) break;
    while (seg + 2 < keyframes.size() && t >= keyframes[seg + 1].t) ++seg;
    const auto& k0 = keyframes[seg];
    const auto& k1 = keyframes[seg + 1];
    const double span = k1.t - k0.t;
    const double f = span > 0.0 ? std::min(1.0, std::max(0.0, (t - k0.t) / span)) : 1.0;
    const Vec3 v = k0.velocity + f * (k1.velocity - k0.velocity);
    const Vec3 a = span > 0.0 && t < k1.t ? Vec3((k1.velocity - k0.velocity) / span) : Vec3(Vec3::Zero());
    const double truth = model.power(v, a);
    FlightLogSample s;
    s.t = t;
    s.velocity = v + Vec3(noise(velocity_noise), noise(velocity_noise), noise(velocity_noise));
    s.power = std::max(0.0, truth + noise(power_noise));
    out.voltages.push_back(25.2 - 2.5e-5 * energy);
    energy += truth * dt;
    out.true_power.push_back(truth);
    out.log.samples.push_back(s);
  }
  return out;
}

}  // namespace arena
