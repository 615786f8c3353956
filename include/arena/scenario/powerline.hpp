#pragma once
/// @file A procedural power-line corridor (the scenes of the paper's Sec. V: high-voltage lines inspected by the
/// LineDrone): lattice pylons, conductors hanging as catenaries between insulator attachment points, an optional
/// ground wire, rolling ground and trees, with one non-insertion zone per pylon and zones covering every
/// conductor span including its sag.
///
/// Geometry. Pylon 1 stands at the origin; the line runs along +x and turns by `turn_deg` at every intermediate
/// pylon, whose cross-arms follow the bisector. A pylon of height H is a four-legged lattice tower: the body
/// tapers from a base half-width 0.08 H + 1 m up to the waist (the lowest cross-arm), 0.02 H + 0.9 m wide
/// above, braced with X panels on its four faces, and ends in a peak carrying the ground wire at H.
/// One circuit: three phases, two arms at 0.70 H (both sides) and one at 0.85 H (one side). Two circuits:
/// six phases on arms at 0.62 H, 0.76 H and 0.90 H on both sides. Insulator strings hang `insulator_length`
/// below the arm tips; the conductors are catenaries between consecutive strings with the given mid-span sag
/// (the ground wire sags 0.8 of it). Every random choice (span lengths, heights and sags varied by `jitter`,
/// terrain, trees) comes from the seed.
///
/// Start and goal: on opposite sides of the line, 10 m beyond the arm tips, around pylon 2 (around mid-span for
/// a single span), the start at 0.5 H, the goal at 0.9 H, so that the straight line between them crosses the
/// line inside the conductor bundle next to the pylon: every path has to trade threading through the bundle
/// (short, close to the conductors and through their zones) against going over the ground wire (a climb) or
/// under the sagging conductors (a longer way down and up).

#include <string>

#include "arena/scenario/scene.hpp"

namespace arena::scenario {

struct PowerlineOptions {
  CommonOptions common;
  int spans = 2;                 ///< number of spans (pylons = spans + 1), 1..8
  double span_length = 60.0;     ///< m, mean span, 20..400
  double pylon_height = 30.0;    ///< m, 12..80
  int circuits = 1;              ///< 1 (three phases) or 2 (six phases)
  double sag = 3.0;              ///< m, mid-span sag of the phase conductors, >= 0
  bool ground_wire = true;       ///< a ground (shield) wire between the pylon peaks
  int trees = 0;                 ///< trees beside the cleared right-of-way, 0..200
  double terrain = 0.0;          ///< m, amplitude of the rolling ground, 0..10
  double turn_deg = 0.0;         ///< line angle at every intermediate pylon, -45..45
  double corridor_width = 60.0;  ///< m, width of the mapped corridor
  double insulator_length = 2.0; ///< m, 0.5..5
  double jitter = 0.1;           ///< relative random variation of span lengths, pylon heights and sags, 0..0.3
  std::string zone_grouping = "conductor";  ///< "conductor": a zone per conductor and span; "span": one per span

  /// Throws InvalidInput naming the option (--spans, --sag, ...) and the value.
  void validate() const;
};

/// Builds the corridor. Throws InvalidInput naming the option for impossible parameters: a zero span count,
/// a negative sag, a sag that lets a conductor hang within 6 m of the ground, a start inside a solid, ...
Scene generatePowerline(const PowerlineOptions& options);

}  // namespace arena::scenario
