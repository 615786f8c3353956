#pragma once
/// @file A tiny self-contained plotting helper: 2D plots as inline SVG, collected into one HTML page that
/// opens in any browser with no network access and no script.
///
/// A Plot is a plain struct: fill its members and call svg(). Layers, drawn in this order:
///   heat map (rectangular cells coloured by value) → bands (shaded x or y ranges) → series (markers and/or
///   polylines; markers may be coloured by a value) → reference lines (horizontal or vertical).
/// Axes get "nice" ticks (1, 2, 2.5, 5 × 10^k) and labels; a legend is drawn right of the plot area for every
/// element with a non-empty label, and a colour bar when a heat map or valued markers are present.
/// Non-finite data points are skipped. Output is deterministic (same input, same bytes).
///
/// Example (a Bland–Altman plot):
///   plot::Plot p; p.title = "Bland–Altman"; p.x_label = "mean (W)"; p.y_label = "difference (W)";
///   p.series.push_back(plot::Series::markers("flights", means, diffs));
///   p.lines.push_back(plot::ReferenceLine::atY(bias, "mean difference"));
///   plot::HtmlReport page("Power model validation"); page.addPlot(p); page.write("out.html");

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace arena::plot {

enum class Marker { none, circle, square, diamond, cross };

/// A data series: points (x[i], y[i]), drawn as markers, as a polyline in the given order, or both.
struct Series {
  std::string label;           ///< Legend entry; empty: not in the legend.
  std::vector<double> x, y;    ///< Same length (the shorter one wins).
  std::string color;           ///< CSS colour; empty: the next colour of the palette.
  bool line = false;           ///< Join the points in order.
  Marker marker = Marker::circle;
  double marker_size = 3.5;    ///< Marker radius in px.
  double line_width = 1.5;     ///< px
  bool dashed = false;         ///< Dashed polyline.
  /// Optional, same length as x: each marker is filled with the colour scale at this value (a scatter
  /// heat map, e.g. values on a simplex); the plot then shows a colour bar.
  std::vector<double> values;

  /// Markers only.
  static Series markers(std::string label, std::vector<double> x, std::vector<double> y, std::string color = "");
  /// A polyline without markers.
  static Series polyline(std::string label, std::vector<double> x, std::vector<double> y, std::string color = "");
};

/// A horizontal (y = position) or vertical (x = position) line across the whole plot area.
struct ReferenceLine {
  enum Orientation { horizontal, vertical };
  Orientation orientation = horizontal;
  double position = 0.0;
  std::string label;   ///< Legend entry; empty: not in the legend.
  std::string color;   ///< Empty: dark grey.
  bool dashed = true;
  double width = 1.5;

  static ReferenceLine atY(double y, std::string label = "", std::string color = "", bool dashed = true);
  static ReferenceLine atX(double x, std::string label = "", std::string color = "", bool dashed = true);
};

/// A shaded range of x (vertical band) or of y (horizontal band).
struct Band {
  enum Orientation { x_range, y_range };
  Orientation orientation = x_range;
  double from = 0.0, to = 0.0;
  std::string label;
  std::string color;   ///< Empty: light grey.
  double opacity = 0.15;

  static Band overX(double from, double to, std::string label = "", std::string color = "");
  static Band overY(double from, double to, std::string label = "", std::string color = "");
};

/// Rectangular cells: cell (i, j) spans [x_edges[i], x_edges[i+1]] × [y_edges[j], y_edges[j+1]] and is
/// coloured by values[j * (x_edges.size() - 1) + i]; a non-finite value leaves the cell empty.
struct HeatMap {
  std::vector<double> x_edges, y_edges;
  std::vector<double> values;
};

struct Plot {
  std::string title, x_label, y_label;
  double width = 760;    ///< Total SVG width in px (legend included).
  double height = 460;   ///< Total SVG height in px.
  /// Axis ranges; unset: from the data (and lines, bands, heat map), padded and rounded to ticks.
  std::optional<std::pair<double, double>> x_range, y_range;
  std::vector<Series> series;
  std::vector<ReferenceLine> lines;
  std::vector<Band> bands;
  std::optional<HeatMap> heat_map;
  std::string color_scale_label;  ///< Title of the colour bar.
  /// Range of the colour scale; unset: from the heat-map values and the series values.
  std::optional<std::pair<double, double>> color_range;

  /// The plot as one <svg> element.
  std::string svg() const;
};

/// Tick positions covering [lo, hi] with about `target` ticks at a nice step (1, 2, 2.5 or 5 × 10^k).
/// Returns at least two ticks; the first is <= lo and the last >= hi.
std::vector<double> niceTicks(double lo, double hi, int target = 6);

/// Colour (CSS "#rrggbb") of the perceptually ordered scale (viridis-like) at t in [0, 1] (clamped).
std::string scaleColor(double t);

/// Escapes &, <, >, " and ' for XML/HTML text and attributes.
std::string escapeXml(const std::string& text);

/// One self-contained HTML page: a title, then headings, paragraphs, preformatted blocks and plots in the
/// order added.
class HtmlReport {
 public:
  explicit HtmlReport(std::string title);
  void addParagraph(const std::string& text);  ///< Plain text (escaped).
  void addPreformatted(const std::string& text);
  void addPlot(const Plot& plot);
  std::string html() const;
  /// Writes the page atomically (no partial file on failure). Throws InvalidInput naming the path.
  void write(const std::string& path) const;

 private:
  std::string title_;
  std::string body_;
};

}  // namespace arena::plot
