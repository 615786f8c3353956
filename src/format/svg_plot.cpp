#include "arena/format/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <sstream>

#include "arena/format/csv.hpp"

namespace arena::plot {
namespace {

const char* const kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr int kPaletteSize = 10;

// Anchors of the viridis colour map at t = 0, 1/7, ..., 1.
const unsigned kViridis[8][3] = {{68, 1, 84},    {70, 50, 126},  {54, 92, 141},  {39, 127, 142},
                                 {31, 161, 135}, {74, 193, 109}, {160, 218, 57}, {253, 231, 37}};

std::string px(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f", v);
  return buffer;
}

// Tick label with as many decimals as the step needs.
std::string tickLabel(double value, double step) {
  char buffer[48];
  if (value == 0.0 || std::fabs(value) < step * 1e-9) return "0";
  const double magnitude = std::fabs(value);
  if (magnitude >= 1e6 || step < 1e-4) {
    std::snprintf(buffer, sizeof(buffer), "%g", value);
    return buffer;
  }
  int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  // A step like 2.5 × 10^k needs one more decimal.
  const double scaled = step / std::pow(10.0, -decimals);
  if (std::fabs(scaled - std::round(scaled)) > 1e-6) ++decimals;
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

// Domain and ticks of one axis.
struct Axis {
  double lo = 0, hi = 1;
  std::vector<double> ticks;
};

Axis makeAxis(const Range& data, const std::optional<std::pair<double, double>>& fixed) {
  Axis axis;
  if (fixed && std::isfinite(fixed->first) && std::isfinite(fixed->second) && fixed->second > fixed->first) {
    axis.lo = fixed->first;
    axis.hi = fixed->second;
    for (double t : niceTicks(axis.lo, axis.hi))
      if (t >= axis.lo - 1e-12 * (axis.hi - axis.lo) && t <= axis.hi + 1e-12 * (axis.hi - axis.lo))
        axis.ticks.push_back(t);
    return axis;
  }
  double lo = data.empty() ? 0.0 : data.lo;
  double hi = data.empty() ? 1.0 : data.hi;
  if (!(hi > lo)) {
    const double pad = lo == 0.0 ? 1.0 : std::fabs(lo) * 0.05;
    lo -= pad;
    hi += pad;
  } else {
    // Pad a little so that markers do not sit on the frame, but never across zero (a time or a speed
    // axis starting at 0 stays at 0).
    const double pad = (hi - lo) * 0.03;
    lo = lo >= 0.0 ? std::max(0.0, lo - pad) : lo - pad;
    hi = hi <= 0.0 ? std::min(0.0, hi + pad) : hi + pad;
  }
  axis.ticks = niceTicks(lo, hi);
  axis.lo = axis.ticks.front();
  axis.hi = axis.ticks.back();
  return axis;
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string markerSvg(Marker marker, double x, double y, double r, const std::string& fill,
                      const std::string& stroke) {
  std::ostringstream out;
  switch (marker) {
    case Marker::none:
      break;
    case Marker::circle:
      out << "<circle cx=\"" << px(x) << "\" cy=\"" << px(y) << "\" r=\"" << px(r) << "\" fill=\"" << fill
          << "\" stroke=\"" << stroke << "\" stroke-width=\"0.8\"/>";
      break;
    case Marker::square:
      out << "<rect x=\"" << px(x - r) << "\" y=\"" << px(y - r) << "\" width=\"" << px(2 * r) << "\" height=\""
          << px(2 * r) << "\" fill=\"" << fill << "\" stroke=\"" << stroke << "\" stroke-width=\"0.8\"/>";
      break;
    case Marker::diamond:
      out << "<polygon points=\"" << px(x) << "," << px(y - 1.3 * r) << " " << px(x + 1.3 * r) << "," << px(y)
          << " " << px(x) << "," << px(y + 1.3 * r) << " " << px(x - 1.3 * r) << "," << px(y) << "\" fill=\""
          << fill << "\" stroke=\"" << stroke << "\" stroke-width=\"0.8\"/>";
      break;
    case Marker::cross:
      out << "<path d=\"M" << px(x - r) << " " << px(y - r) << "L" << px(x + r) << " " << px(y + r) << "M"
          << px(x - r) << " " << px(y + r) << "L" << px(x + r) << " " << px(y - r) << "\" stroke=\"" << fill
          << "\" stroke-width=\"1.6\" fill=\"none\"/>";
      break;
  }
  return out.str();
}

struct LegendEntry {
  enum Kind { series, line, band } kind;
  std::string color;
  std::string label;
  bool dashed = false;
  bool draw_line = false;
  Marker marker = Marker::none;
  double opacity = 1.0;
};

}  // namespace

Series Series::markers(std::string label, std::vector<double> x, std::vector<double> y, std::string color) {
  Series s;
  s.label = std::move(label);
  s.x = std::move(x);
  s.y = std::move(y);
  s.color = std::move(color);
  return s;
}

Series Series::polyline(std::string label, std::vector<double> x, std::vector<double> y, std::string color) {
  Series s = markers(std::move(label), std::move(x), std::move(y), std::move(color));
  s.line = true;
  s.marker = Marker::none;
  return s;
}

ReferenceLine ReferenceLine::atY(double y, std::string label, std::string color, bool dashed) {
  ReferenceLine l;
  l.orientation = horizontal;
  l.position = y;
  l.label = std::move(label);
  l.color = std::move(color);
  l.dashed = dashed;
  return l;
}

ReferenceLine ReferenceLine::atX(double x, std::string label, std::string color, bool dashed) {
  ReferenceLine l = atY(x, std::move(label), std::move(color), dashed);
  l.orientation = vertical;
  return l;
}

Band Band::overX(double from, double to, std::string label, std::string color) {
  Band b;
  b.orientation = x_range;
  b.from = from;
  b.to = to;
  b.label = std::move(label);
  b.color = std::move(color);
  return b;
}

Band Band::overY(double from, double to, std::string label, std::string color) {
  Band b = overX(from, to, std::move(label), std::move(color));
  b.orientation = y_range;
  return b;
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.0, 1.0};
  if (hi < lo) std::swap(lo, hi);
  if (!(hi > lo)) {
    const double pad = lo == 0.0 ? 1.0 : std::fabs(lo) * 0.05;
    lo -= pad;
    hi += pad;
  }
  target = std::max(target, 2);
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  const double nice = norm <= 1.0 ? 1.0 : norm <= 2.0 ? 2.0 : norm <= 2.5 ? 2.5 : norm <= 5.0 ? 5.0 : 10.0;
  const double step = nice * magnitude;
  const double first = std::floor(lo / step + 1e-9) * step;
  const double last = std::ceil(hi / step - 1e-9) * step;
  const long count = std::max(1L, std::lround((last - first) / step));
  std::vector<double> ticks;
  for (long i = 0; i <= count; ++i) {
    double t = first + static_cast<double>(i) * step;
    if (std::fabs(t) < step * 1e-9) t = 0.0;
    ticks.push_back(t);
  }
  return ticks;
}

std::string scaleColor(double t) {
  if (!std::isfinite(t)) t = 0.0;
  t = std::clamp(t, 0.0, 1.0) * 7.0;
  const int i = std::min(6, static_cast<int>(std::floor(t)));
  const double f = t - i;
  char buffer[8];
  unsigned rgb[3];
  for (int c = 0; c < 3; ++c)
    rgb[c] = static_cast<unsigned>(std::lround(kViridis[i][c] + f * (double(kViridis[i + 1][c]) - kViridis[i][c])));
  std::snprintf(buffer, sizeof(buffer), "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return buffer;
}

std::string escapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

/// What the data spans: x, y and the colour values, from the series, lines, bands and the heat map.
struct DataRanges {
  Range x, y, values;
  bool has_heat = false;
};

DataRanges dataRanges(const Plot& plot) {
  DataRanges r;
  for (const auto& s : plot.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      r.x.add(s.x[i]);
      r.y.add(s.y[i]);
      if (i < s.values.size()) r.values.add(s.values[i]);
    }
  }
  for (const auto& l : plot.lines) (l.orientation == ReferenceLine::horizontal ? r.y : r.x).add(l.position);
  for (const auto& b : plot.bands) {
    Range& range = b.orientation == Band::x_range ? r.x : r.y;
    range.add(b.from);
    range.add(b.to);
  }
  const auto& heat_map = plot.heat_map;
  if (heat_map && heat_map->x_edges.size() >= 2 && heat_map->y_edges.size() >= 2) {
    r.has_heat = true;
    for (double e : heat_map->x_edges) r.x.add(e);
    for (double e : heat_map->y_edges) r.y.add(e);
    for (double v : heat_map->values) r.values.add(v);
  }
  return r;
}

/// The colour scale over [lo, hi]: the plot's color_range, else the values' range (widened when it is one value).
struct ColorScale {
  bool present = false;  ///< some value to colour: the plot shows a colour bar
  double lo = 0, hi = 0;

  std::string color(double v) const { return scaleColor((v - lo) / (hi - lo)); }
};

ColorScale colorScale(const Plot& plot, const Range& values) {
  ColorScale c;
  c.present = !values.empty();
  c.lo = values.lo;
  c.hi = values.hi;
  if (plot.color_range && plot.color_range->second > plot.color_range->first) {
    c.lo = plot.color_range->first;
    c.hi = plot.color_range->second;
  }
  if (c.present && !(c.hi > c.lo)) {
    c.lo -= 0.5;
    c.hi += 0.5;
  }
  return c;
}

/// Legend entries in drawing order of kinds (series, lines, bands), and each series' colour.
struct Legend {
  std::vector<LegendEntry> entries;
  std::vector<std::string> series_colors;
};

Legend legendOf(const Plot& plot) {
  Legend legend;
  int palette_index = 0;
  for (const auto& s : plot.series) {
    std::string color = s.color.empty() ? kPalette[palette_index++ % kPaletteSize] : s.color;
    legend.series_colors.push_back(color);
    if (!s.label.empty())
      legend.entries.push_back({LegendEntry::series, color, s.label, s.dashed, s.line, s.marker, 1.0});
  }
  for (const auto& l : plot.lines)
    if (!l.label.empty())
      legend.entries.push_back({LegendEntry::line, l.color.empty() ? "#444444" : l.color, l.label, l.dashed, true,
                                Marker::none, 1.0});
  for (const auto& b : plot.bands)
    if (!b.label.empty())
      legend.entries.push_back({LegendEntry::band, b.color.empty() ? "#888888" : b.color, b.label, false, false,
                                Marker::none, std::max(b.opacity, 0.25)});
  return legend;
}

/// The plot area in px (left, top, width pw, height ph) and the maps from data to px.
struct PlotArea {
  Axis ax, ay;
  double left, top, pw, ph;
  double colorbar_width;

  double X(double x) const { return left + (x - ax.lo) / (ax.hi - ax.lo) * pw; }
  double Y(double y) const { return top + ph - (y - ay.lo) / (ay.hi - ay.lo) * ph; }
};

/// Margins: room for the tick labels left and below, the title above, the colour bar and the legend right.
PlotArea plotArea(const Plot& plot, const DataRanges& data, const Legend& legend, bool has_colorbar) {
  PlotArea a;
  a.ax = makeAxis(data.x, plot.x_range);
  a.ay = makeAxis(data.y, plot.y_range);
  std::size_t longest_label = 0;
  for (const auto& e : legend.entries) longest_label = std::max(longest_label, e.label.size());
  const double legend_width =
      legend.entries.empty() ? 0.0 : std::min(0.45 * plot.width, 40.0 + 6.8 * double(longest_label));
  a.colorbar_width = has_colorbar ? 90.0 : 0.0;
  const double left = 74, top = plot.title.empty() ? 18 : 40, bottom = 54;
  const double right = 18 + legend_width + a.colorbar_width;
  a.left = left;
  a.top = top;
  a.pw = std::max(60.0, plot.width - left - right);
  a.ph = std::max(60.0, plot.height - top - bottom);
  return a;
}

/// An id unique to the plot's content, so that several plots on one page do not share a clip path.
std::string clipId(const Plot& plot) {
  return "clip" + std::to_string(fnv1a(plot.title + "|" + plot.x_label + "|" + plot.y_label + "|" +
                                       std::to_string(plot.series.size()) + "|" + px(plot.width) + "|" +
                                       px(plot.height)) %
                                 1000000007ull);
}

void writeHeader(std::ostream& out, const Plot& plot, const PlotArea& a, const std::string& clip_id) {
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(plot.width) << "\" height=\"" << px(plot.height)
      << "\" viewBox=\"0 0 " << px(plot.width) << " " << px(plot.height)
      << "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n";
  out << "<defs><clipPath id=\"" << clip_id << "\"><rect x=\"" << px(a.left) << "\" y=\"" << px(a.top)
      << "\" width=\"" << px(a.pw) << "\" height=\"" << px(a.ph) << "\"/></clipPath></defs>\n";
  out << "<rect x=\"0\" y=\"0\" width=\"" << px(plot.width) << "\" height=\"" << px(plot.height)
      << "\" fill=\"white\"/>\n";
  if (!plot.title.empty())
    out << "<text x=\"" << px(a.left + a.pw / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\" "
        << "font-weight=\"bold\">" << escapeXml(plot.title) << "</text>\n";
}

void writeGrid(std::ostream& out, const PlotArea& a) {
  out << "<g stroke=\"#e4e4e4\" stroke-width=\"1\">\n";
  for (double t : a.ax.ticks)
    out << "<line x1=\"" << px(a.X(t)) << "\" y1=\"" << px(a.top) << "\" x2=\"" << px(a.X(t)) << "\" y2=\""
        << px(a.top + a.ph) << "\"/>\n";
  for (double t : a.ay.ticks)
    out << "<line x1=\"" << px(a.left) << "\" y1=\"" << px(a.Y(t)) << "\" x2=\"" << px(a.left + a.pw) << "\" y2=\""
        << px(a.Y(t)) << "\"/>\n";
  out << "</g>\n";
}

void writeHeatMap(std::ostream& out, const HeatMap& hm, const PlotArea& a, const ColorScale& scale) {
  const std::size_t nx = hm.x_edges.size() - 1, ny = hm.y_edges.size() - 1;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t k = j * nx + i;
      if (k >= hm.values.size() || !std::isfinite(hm.values[k])) continue;
      const double x0 = a.X(std::min(hm.x_edges[i], hm.x_edges[i + 1]));
      const double x1 = a.X(std::max(hm.x_edges[i], hm.x_edges[i + 1]));
      const double y0 = a.Y(std::max(hm.y_edges[j], hm.y_edges[j + 1]));
      const double y1 = a.Y(std::min(hm.y_edges[j], hm.y_edges[j + 1]));
      out << "<rect x=\"" << px(x0) << "\" y=\"" << px(y0) << "\" width=\"" << px(x1 - x0) << "\" height=\""
          << px(y1 - y0) << "\" fill=\"" << scale.color(hm.values[k]) << "\"/>\n";
    }
}

void writeBands(std::ostream& out, const std::vector<Band>& bands, const PlotArea& a) {
  for (const auto& b : bands) {
    const std::string color = b.color.empty() ? "#888888" : b.color;
    double x0 = a.left, x1 = a.left + a.pw, y0 = a.top, y1 = a.top + a.ph;
    if (b.orientation == Band::x_range) {
      x0 = a.X(std::min(b.from, b.to));
      x1 = a.X(std::max(b.from, b.to));
    } else {
      y0 = a.Y(std::max(b.from, b.to));
      y1 = a.Y(std::min(b.from, b.to));
    }
    out << "<rect x=\"" << px(x0) << "\" y=\"" << px(y0) << "\" width=\"" << px(x1 - x0) << "\" height=\""
        << px(y1 - y0) << "\" fill=\"" << color << "\" fill-opacity=\"" << px(b.opacity) << "\"/>\n";
  }
}

/// A series' polyline (broken at non-finite points) and its markers (filled by value when it has values).
void writeSeries(std::ostream& out, const Series& s, const std::string& color, const PlotArea& a,
                 const ColorScale& scale) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  if (s.line) {
    std::string points;
    const auto flush = [&]() {
      if (points.empty()) return;
      out << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"" << px(s.line_width) << "\""
          << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << " points=\"" << points << "\"/>\n";
      points.clear();
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      if (!points.empty()) points += ' ';
      points += px(a.X(s.x[i])) + "," + px(a.Y(s.y[i]));
    }
    flush();
  }
  if (s.marker != Marker::none) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const bool valued = i < s.values.size() && std::isfinite(s.values[i]);
      const std::string fill = valued ? scale.color(s.values[i]) : color;
      out << markerSvg(s.marker, a.X(s.x[i]), a.Y(s.y[i]), s.marker_size, fill, valued ? "#333333" : "white")
          << "\n";
    }
  }
}

void writeReferenceLines(std::ostream& out, const std::vector<ReferenceLine>& lines, const PlotArea& a) {
  for (const auto& l : lines) {
    const std::string color = l.color.empty() ? "#444444" : l.color;
    double x0, x1, y0, y1;
    if (l.orientation == ReferenceLine::horizontal) {
      x0 = a.left, x1 = a.left + a.pw, y0 = y1 = a.Y(l.position);
    } else {
      y0 = a.top, y1 = a.top + a.ph, x0 = x1 = a.X(l.position);
    }
    out << "<line x1=\"" << px(x0) << "\" y1=\"" << px(y0) << "\" x2=\"" << px(x1) << "\" y2=\"" << px(y1)
        << "\" stroke=\"" << color << "\" stroke-width=\"" << px(l.width) << "\""
        << (l.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
  }
}

/// The frame, the ticks with their labels, the axis labels.
void writeAxes(std::ostream& out, const Plot& plot, const PlotArea& a) {
  const double left = a.left, top = a.top, pw = a.pw, ph = a.ph;
  out << "<rect x=\"" << px(left) << "\" y=\"" << px(top) << "\" width=\"" << px(pw) << "\" height=\"" << px(ph)
      << "\" fill=\"none\" stroke=\"#333333\" stroke-width=\"1\"/>\n";
  const double xstep = a.ax.ticks.size() > 1 ? a.ax.ticks[1] - a.ax.ticks[0] : 1.0;
  const double ystep = a.ay.ticks.size() > 1 ? a.ay.ticks[1] - a.ay.ticks[0] : 1.0;
  for (double t : a.ax.ticks) {
    out << "<line x1=\"" << px(a.X(t)) << "\" y1=\"" << px(top + ph) << "\" x2=\"" << px(a.X(t)) << "\" y2=\""
        << px(top + ph + 5) << "\" stroke=\"#333333\"/>";
    out << "<text x=\"" << px(a.X(t)) << "\" y=\"" << px(top + ph + 18) << "\" text-anchor=\"middle\">"
        << escapeXml(tickLabel(t, xstep)) << "</text>\n";
  }
  for (double t : a.ay.ticks) {
    out << "<line x1=\"" << px(left - 5) << "\" y1=\"" << px(a.Y(t)) << "\" x2=\"" << px(left) << "\" y2=\""
        << px(a.Y(t)) << "\" stroke=\"#333333\"/>";
    out << "<text x=\"" << px(left - 8) << "\" y=\"" << px(a.Y(t) + 4) << "\" text-anchor=\"end\">"
        << escapeXml(tickLabel(t, ystep)) << "</text>\n";
  }
  if (!plot.x_label.empty())
    out << "<text x=\"" << px(left + pw / 2) << "\" y=\"" << px(top + ph + 40) << "\" text-anchor=\"middle\">"
        << escapeXml(plot.x_label) << "</text>\n";
  if (!plot.y_label.empty())
    out << "<text x=\"16\" y=\"" << px(top + ph / 2) << "\" text-anchor=\"middle\" transform=\"rotate(-90 16 "
        << px(top + ph / 2) << ")\">" << escapeXml(plot.y_label) << "</text>\n";
}

/// The colour bar at x = cursor: 32 steps of the scale, its ticks and its title.
void writeColorBar(std::ostream& out, const Plot& plot, const PlotArea& a, const ColorScale& scale, double cursor) {
  const double vlo = scale.lo, vhi = scale.hi;
  const double bar_w = 16, bar_top = a.top + 14, bar_h = std::min(a.ph - 14, 260.0);
  const int steps = 32;
  for (int i = 0; i < steps; ++i) {
    const double t = (i + 0.5) / steps;
    out << "<rect x=\"" << px(cursor) << "\" y=\"" << px(bar_top + bar_h * (1.0 - double(i + 1) / steps))
        << "\" width=\"" << px(bar_w) << "\" height=\"" << px(bar_h / steps + 0.5) << "\" fill=\"" << scaleColor(t)
        << "\"/>\n";
  }
  out << "<rect x=\"" << px(cursor) << "\" y=\"" << px(bar_top) << "\" width=\"" << px(bar_w) << "\" height=\""
      << px(bar_h) << "\" fill=\"none\" stroke=\"#333333\"/>\n";
  const std::vector<double> cticks = niceTicks(vlo, vhi, 5);
  const double cstep = cticks.size() > 1 ? cticks[1] - cticks[0] : 1.0;
  for (double t : cticks) {
    if (t < vlo - 1e-12 * (vhi - vlo) || t > vhi + 1e-12 * (vhi - vlo)) continue;
    const double y = bar_top + bar_h * (1.0 - (t - vlo) / (vhi - vlo));
    out << "<text x=\"" << px(cursor + bar_w + 4) << "\" y=\"" << px(y + 4) << "\">" << escapeXml(tickLabel(t, cstep))
        << "</text>\n";
  }
  if (!plot.color_scale_label.empty())
    out << "<text x=\"" << px(cursor) << "\" y=\"" << px(a.top + 6) << "\">" << escapeXml(plot.color_scale_label)
        << "</text>\n";
}

/// The legend at x = cursor, one entry per 19 px: a swatch (band) or a line and a marker, then the label.
void writeLegend(std::ostream& out, const std::vector<LegendEntry>& entries, const PlotArea& a, double cursor) {
  double ly = a.top + 12;
  for (const auto& e : entries) {
    const double x0 = cursor, x1 = cursor + 24, yc = ly;
    if (e.kind == LegendEntry::band) {
      out << "<rect x=\"" << px(x0) << "\" y=\"" << px(yc - 6) << "\" width=\"24\" height=\"12\" fill=\"" << e.color
          << "\" fill-opacity=\"" << px(e.opacity) << "\"/>";
    } else {
      if (e.draw_line)
        out << "<line x1=\"" << px(x0) << "\" y1=\"" << px(yc) << "\" x2=\"" << px(x1) << "\" y2=\"" << px(yc)
            << "\" stroke=\"" << e.color << "\" stroke-width=\"2\"" << (e.dashed ? " stroke-dasharray=\"6 4\"" : "")
            << "/>";
      out << markerSvg(e.marker, (x0 + x1) / 2, yc, 3.5, e.color, "white");
    }
    out << "<text x=\"" << px(x1 + 6) << "\" y=\"" << px(yc + 4) << "\">" << escapeXml(e.label) << "</text>\n";
    ly += 19;
  }
}

}  // namespace

std::string Plot::svg() const {
  const DataRanges data = dataRanges(*this);
  const ColorScale scale = colorScale(*this, data.values);
  const Legend legend = legendOf(*this);
  const PlotArea area = plotArea(*this, data, legend, scale.present);
  const std::string clip_id = clipId(*this);

  std::ostringstream out;
  writeHeader(out, *this, area, clip_id);
  writeGrid(out, area);
  // The data layers, clipped to the plot area: heat map, bands, series, reference lines.
  out << "<g clip-path=\"url(#" << clip_id << ")\">\n";
  if (data.has_heat) writeHeatMap(out, *heat_map, area, scale);
  writeBands(out, bands, area);
  for (std::size_t si = 0; si < series.size(); ++si)
    writeSeries(out, series[si], legend.series_colors[si], area, scale);
  writeReferenceLines(out, lines, area);
  out << "</g>\n";
  writeAxes(out, *this, area);

  double cursor = area.left + area.pw + 16;
  if (scale.present) {
    writeColorBar(out, *this, area, scale, cursor);
    cursor += area.colorbar_width;
  }
  writeLegend(out, legend.entries, area, cursor);
  out << "</svg>\n";
  return out.str();
}

HtmlReport::HtmlReport(std::string title) : title_(std::move(title)) {}


void HtmlReport::addParagraph(const std::string& text) { body_ += "<p>" + escapeXml(text) + "</p>\n"; }

void HtmlReport::addPreformatted(const std::string& text) { body_ += "<pre>" + escapeXml(text) + "</pre>\n"; }

void HtmlReport::addPlot(const Plot& plot) { body_ += "<figure>\n" + plot.svg() + "</figure>\n"; }

std::string HtmlReport::html() const {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escapeXml(title_) +
         "</title>\n<style>body{font-family:Helvetica,Arial,sans-serif;max-width:960px;margin:2em auto;"
         "padding:0 1em;color:#222}pre{background:#f5f5f5;padding:.6em;overflow-x:auto}figure{margin:1em 0}"
         "</style>\n</head>\n<body>\n<h1>" +
         escapeXml(title_) + "</h1>\n" + body_ + "</body>\n</html>\n";
}

void HtmlReport::write(const std::string& path) const { writeTextFileAtomically(path, html()); }

}  // namespace arena::plot
