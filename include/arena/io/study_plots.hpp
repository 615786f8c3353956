#pragma once
/// @file The studies' figures as SVG plots (include/arena/format/svg_plot.hpp), like the paper's Fig. 4 and 5.

#include <array>

#include "arena/format/svg_plot.hpp"
#include "arena/study/analysis.hpp"

namespace arena::study {

/// Paper Fig. 4: per objective (time, safety, energy), a heat map of the selected trajectory's mean value
/// over the runs at each point of the simplex, x = k_T, y = k_S, with k_E = 1 - k_T - k_S along the 45°
/// diagonal (drawn, ticked every 0.2); runs more than 3σ from the study's mean marked in red, the largest
/// value named in the legend; the colour scale spans the points' means.
std::array<plot::Plot, 3> sensitivityPlots(const SensitivitySummary& summary);

/// Paper Fig. 5: per Metric (mean obstacle distance, duration, energy), the selected trajectory's value
/// against the risk level, one line per risk; the benchmark range shaded and each benchmark's value dashed.
std::array<plot::Plot, 3> riskPlots(const RiskSummary& summary);
/// The same for the selected trajectory's minimum clearance (min_clearance_m), the quantity the safety risks
/// answer to ("Response to each risk"): one line per risk, each benchmark's value dashed.
plot::Plot riskMinClearancePlot(const RiskSummary& summary);

}  // namespace arena::study
