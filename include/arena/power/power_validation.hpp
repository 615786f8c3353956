#pragma once
/// @file Validating a power model as the paper does (Sec. V, Fig. bland_altman_plot): hold out flights,
/// report the mean difference, its standard deviation, the limits of agreement (± 1.96 SD) and the mean
/// absolute error as a percentage of the full power range; Bland–Altman plot; model versus measurement
/// along a flown trajectory.
///
/// Conventions (the paper does not spell them out):
/// - difference d_i = measured_i - model_i (W), the authors' sign (their script plots empirical - model);
///   it is measured along the flight direction (the planner evaluates P(v̂) along v̂). The authors' script
///   instead used the signed Euclidean distance from the measured point P v̂ to the nearest point of the
///   quadric, which is never larger in magnitude.
/// - SD is the sample standard deviation (n - 1); limits of agreement are mean ± 1.96 SD.
/// - full power range = max - min of the measured steady powers over all flights of the table (fit and
///   validation), as in the authors' script. The paper's "0.97 % of the full power range" is the mean
///   difference (11 W) over that range (1137.6 W); this report gives both |mean difference| and MAE as % of it.

#include <functional>
#include <string>
#include <vector>

#include "arena/format/svg_plot.hpp"
#include "arena/power/flight_log.hpp"
#include "arena/power/steady_flight.hpp"
#include "arena/power/vehicle_profile.hpp"

namespace arena {

/// Power of a model at a direction (need not be normalised) and speed, W.
using PowerFunction = std::function<double(const Vec3& direction, double speed)>;

struct ValidationPoint {
  SteadyFlight flight;
  double model_power = 0.0;  ///< W
  double difference = 0.0;   ///< measured - model, W
  bool used_for_fit = false; ///< excluded from the statistics
};

struct PowerValidation {
  std::vector<ValidationPoint> points;  ///< every flight of the table, in order
  std::size_t count = 0;                ///< flights in the statistics (not used for the fit)
  double mean_difference = 0.0;         ///< W
  double sd_difference = 0.0;           ///< W (n - 1)
  double lower_limit = 0.0, upper_limit = 0.0;  ///< mean ∓ 1.96 SD, W
  double mean_absolute_error = 0.0;     ///< W
  double rms_error = 0.0;               ///< W
  double max_absolute_error = 0.0;      ///< W
  double power_min = 0.0, power_max = 0.0, power_range = 0.0;  ///< measured, all flights, W
  double bias_percent_of_range = 0.0;   ///< 100 |mean difference| / range (the paper's 0.97 %)
  double mae_percent_of_range = 0.0;    ///< 100 MAE / range
};

/// Statistics of `model` on `flights`; flights with used_for_fit[i] are listed but excluded. Throws
/// InvalidInput if fewer than two flights remain or the flights are empty.
PowerValidation validatePowerModel(const PowerFunction& model, const std::vector<SteadyFlight>& flights,
                                   const std::vector<bool>& used_for_fit);

/// The profile's power(direction, speed) on `flights`; with `exclude_axis_flights` the six axis flights
/// (the paper's fit data) are marked used_for_fit.
PowerValidation validateVehicleProfile(const VehicleProfile& profile, const std::vector<SteadyFlight>& flights,
                                       bool exclude_axis_flights = true);

/// A short multi-line text report of the statistics, with the paper's figures for comparison.
std::string validationSummary(const PowerValidation& validation);

/// Bland–Altman plot: x = (measured + model) / 2, y = measured - model; validation flights by group
/// (ascending, horizontal, descending), fit flights as vertical lines, mean and limits of agreement.
plot::Plot blandAltmanPlot(const PowerValidation& validation, const std::string& title);

/// Model versus measurement along a flown trajectory (a time-series log).
struct TrajectoryComparison {
  std::vector<double> t, speed, measured, model;  ///< per log sample
  std::vector<double> measured_smoothed;          ///< centred moving mean of `measured` over `window` s
  double window = 1.0;                            ///< s
  double mean_difference = 0.0;                   ///< mean of measured - model, W
  double mean_absolute_error = 0.0;               ///< W, sample by sample (includes the sensor noise)
  double smoothed_mean_absolute_error = 0.0;      ///< W, |moving mean - model| (less noise, same lags)
  double measured_energy = 0.0, model_energy = 0.0;  ///< ∫ P dt (trapezoid), J
};

/// Evaluates profile.power(v̂(t), |v(t)|) at every sample of the log; `window` (s) is the width of the
/// moving mean of the measured power.
TrajectoryComparison compareAlongLog(const VehicleProfile& profile, const FlightLog& log, double window = 1.0);
/// Plots measured and model power against time (and the speed on a second plot).
std::vector<plot::Plot> trajectoryPowerPlots(const TrajectoryComparison& comparison, const std::string& title);

}  // namespace arena
