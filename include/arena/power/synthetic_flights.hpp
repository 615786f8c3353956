#pragma once
/// @file Synthetic flight tests, for tests and demos: a published rotary-wing power model plus a documented
/// climb/descent term and seeded Gaussian measurement noise, and the paper's 42-direction protocol.
///
/// Horizontal power (Zeng, Xu & Zhang 2019, "Energy minimization for wireless communication with rotary-wing
/// UAV", IEEE Trans. Wireless Commun. 18(4), eq. (12)), V the horizontal speed:
///   P_h(V) = P0 (1 + 3V²/U_tip²) + Pi (sqrt(1 + V⁴/(4 v0⁴)) - V²/(2 v0²))^½ + ½ d0 ρ s A V³.
/// Vertical term (classical momentum theory of a rotor in axial flight, e.g. Leishman, Principles of
/// Helicopter Aerodynamics, ch. 2): climbing at v_z > 0 the rotor power is P/P_hover = x + sqrt(x² + 1) with
/// x = v_z / (2 v0), so the induced-power term changes by
///   ΔP(v_z) = Pi (x + sqrt(x² + 1) - 1)              (≈ W v_z / 2 for small v_z, → W v_z for large v_z).
/// In descent (v_z < 0) momentum theory has no valid solution for 0 < -v_z < 2 v0 (vortex-ring state) and
/// real rotors recover less than the smooth continuation of that formula, so the reduction is scaled by
/// `descent_recovery` in [0, 1] (default 0.5, an assumption, not a published figure):
///   ΔP(v_z) = descent_recovery · Pi (x + sqrt(x² + 1) - 1)   for v_z < 0.
/// Total steady power: P(v) = P_h(|v_xy|) + ΔP(v_z) (additive; the coupling between forward speed and
/// climb is ignored). In a time-series log, accelerations add the kinetic-energy rate m a·v.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/power/flight_log.hpp"
#include "arena/power/steady_flight.hpp"

namespace arena {

/// Parameters of the synthetic rotary-wing vehicle; defaults are Zeng, Xu & Zhang 2019, Table I
/// (their vehicle weighs W = 20 N, so m = 20 / 9.80665 kg).
struct RotaryWingModel {
  double blade_profile_power = 79.86;   ///< P0, W
  double induced_power = 88.63;         ///< Pi, W (hover)
  double tip_speed = 120.0;             ///< U_tip, m/s
  double hover_induced_velocity = 4.03; ///< v0, m/s
  double fuselage_drag_ratio = 0.6;     ///< d0
  double air_density = 1.225;           ///< ρ, kg/m³
  double rotor_solidity = 0.05;         ///< s
  double rotor_disc_area = 0.503;       ///< A, m²
  double descent_recovery = 0.5;        ///< fraction of the ideal descent reduction recovered (assumption)
  double mass_kg = 20.0 / 9.80665;      ///< m, kg (for the kinetic-energy rate in logs)

  /// P_h(V), W (Zeng et al. 2019 eq. (12)).
  double horizontalPower(double horizontal_speed) const;
  /// ΔP(v_z), W (momentum theory; see the file comment).
  double verticalPowerChange(double vertical_speed) const;
  /// Steady power at velocity v, W: P_h(|v_xy|) + ΔP(v_z).
  double steadyPower(const Vec3& velocity) const;
  /// Power while accelerating: steadyPower(v) + m a·v, floored at 1 W.
  double power(const Vec3& velocity, const Vec3& acceleration) const;
};

/// A small deterministic Gaussian source: std::mt19937_64 (portable sequence) and Box–Muller, so that the
/// same seed gives the same numbers with any standard library.
class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed);
  double operator()(double sigma);

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

/// The paper's 42 directions (unit vectors), as flown by the authors' testbench (SAFiRLab/ARENA,
/// power_validation test logs): in the first octant, polar angle from +z θ ∈ {0, 22.5, 45, 67.5, 90}° and
/// azimuth from +x φ ∈ {0, 22.5, 45, 67.5, 90}° (the pole once): 21 directions, each followed by its opposite.
/// They include the six axes (+z/-z, +y/-y, +x/-x) and 36 others.
std::vector<Vec3> paperDirections();

/// Directions on the whole sphere at the paper's 22.5° step: the two poles and polar angles 22.5° … 157.5°
/// × azimuths 0°, 22.5°, … 337.5° (114 directions, symmetric under every axis reflection). The paper's 42
/// directions sample only the first octant and its opposite, so a least-squares quadric fitted on them
/// mistakes the climb/descent asymmetry for an x or y asymmetry (no (+x, -z) flight); this set does not.
std::vector<Vec3> sphereDirections();

/// A label for a direction: "+x", "-x", "+y", "-y", "+z", "-z" for axes, else "el<elevation> az<azimuth>" in degrees.
std::string directionLabel(const Vec3& direction);

struct SyntheticProtocol {
  std::vector<Vec3> directions = paperDirections();
  std::vector<double> speeds = {2.0};  ///< m/s; every direction is flown at every speed.
  double duration = 14.0;              ///< s per steady flight (paper: 14 s).
  int hover_flights = 0;               ///< Extra hover flights (speed 0).
  double noise = 2.0;                  ///< σ of the Gaussian noise on each flight's mean power, W.
  std::uint64_t seed = 1;
};

/// Named presets: "paper42" (the paper's 42 directions at 2 m/s, no hover), "speeds" (the 114
/// sphereDirections() at 1, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20 m/s and one hover flight). Throws InvalidInput
/// for an unknown name.
SyntheticProtocol syntheticPreset(const std::string& name);
std::vector<std::string> syntheticPresetNames();

/// One steady flight per (speed, direction) of the protocol, then the hover flights: velocity = speed ×
/// direction, power = model.steadyPower + noise (redrawn until positive), duration = protocol.duration.
std::vector<SteadyFlight> synthesizeSteadyFlights(const RotaryWingModel& model, const SyntheticProtocol& protocol);

/// A velocity keyframe: the velocity is linear in time between keyframes.
struct VelocityKeyframe {
  double t = 0.0;
  Vec3 velocity = Vec3::Zero();
};

/// Keyframes flying the protocol as a test pilot would: hover `hover_time` s, then for each flight
/// accelerate at `acceleration` to the speed, hold `protocol.duration` s, decelerate, hover `hover_time` s.
std::vector<VelocityKeyframe> protocolKeyframes(const SyntheticProtocol& protocol, double acceleration = 2.2,
                                                double hover_time = 3.0);

/// Keyframes of a short inspection-like flight at 2 m/s (climb, traverses, diagonal descents, a turn), for
/// the model-versus-measurement plot along a flown trajectory.
std::vector<VelocityKeyframe> inspectionKeyframes();

struct SyntheticLog {
  FlightLog log;                 ///< Measured: noisy velocity and power.
  std::vector<double> voltages;  ///< Battery voltage per sample (sags with the energy drawn).
  std::vector<double> true_power;  ///< Noise-free power per sample.
};

/// Samples the keyframed flight at `rate_hz`: velocity (+ noise σ `velocity_noise`), power =
/// model.power(v, a) + noise σ `power_noise`, battery voltage 25.2 V minus 2.5e-5 V per joule drawn.
SyntheticLog synthesizeFlightLog(const RotaryWingModel& model, const std::vector<VelocityKeyframe>& keyframes,
                                 double rate_hz, double power_noise, double velocity_noise, std::uint64_t seed);

}  // namespace arena
