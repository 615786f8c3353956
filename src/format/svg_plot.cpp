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

std::string Plot::svg() const {
  // Data ranges.
  Range xr, yr, vr;
  for (const auto& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xr.add(s.x[i]);
      yr.add(s.y[i]);
      if (i < s.values.size()) vr.add(s.values[i]);
    }
  }
  for (const auto& l : lines) (l.orientation == ReferenceLine::horizontal ? yr : xr).add(l.position);
  for (const auto& b : bands) {
    Range& r = b.orientation == Band::x_range ? xr : yr;
    r.add(b.from);
    r.add(b.to);
  }
  bool has_heat = false;
  if (heat_map && heat_map->x_edges.size() >= 2 && heat_map->y_edges.size() >= 2) {
    has_heat = true;
    for (double e : heat_map->x_edges) xr.add(e);
    for (double e : heat_map->y_edges) yr.add(e);
    for (double v : heat_map->values) vr.add(v);
  }
  const bool has_colorbar = !vr.empty();
  double vlo = vr.lo, vhi = vr.hi;
  if (color_range && color_range->second > color_range->first) {
    vlo = color_range->first;
    vhi = color_range->second;
  }
  if (has_colorbar && !(vhi > vlo)) {
    vlo -= 0.5;
    vhi += 0.5;
  }
  const auto colorOf = [&](double v) { return scaleColor((v - vlo) / (vhi - vlo)); };

  const Axis ax = makeAxis(xr, x_range);
  const Axis ay = makeAxis(yr, y_range);

  // Legend entries (in drawing order of kinds: series, lines, bands).
  std::vector<LegendEntry> legend;
  std::vector<std::string> series_colors;
  int palette_index = 0;
  for (const auto& s : series) {
    std::string color = s.color.empty() ? kPalette[palette_index++ % kPaletteSize] : s.color;
    series_colors.push_back(color);
    if (!s.label.empty())
      legend.push_back({LegendEntry::series, color, s.label, s.dashed, s.line, s.marker, 1.0});
  }
  for (const auto& l : lines)
    if (!l.label.empty())
      legend.push_back({LegendEntry::line, l.color.empty() ? "#444444" : l.color, l.label, l.dashed, true,
                        Marker::none, 1.0});
  for (const auto& b : bands)
    if (!b.label.empty())
      legend.push_back({LegendEntry::band, b.color.empty() ? "#888888" : b.color, b.label, false, false,
                        Marker::none, std::max(b.opacity, 0.25)});

  std::size_t longest_label = 0;
  for (const auto& e : legend) longest_label = std::max(longest_label, e.label.size());
  const double legend_width =
      legend.empty() ? 0.0 : std::min(0.45 * width, 40.0 + 6.8 * double(longest_label));
  const double colorbar_width = has_colorbar ? 90.0 : 0.0;
  const double left = 74, top = title.empty() ? 18 : 40, bottom = 54;
  const double right = 18 + legend_width + colorbar_width;
  const double pw = std::max(60.0, width - left - right);
  const double ph = std::max(60.0, height - top - bottom);
  const auto X = [&](double x) { return left + (x - ax.lo) / (ax.hi - ax.lo) * pw; };
  const auto Y = [&](double y) { return top + ph - (y - ay.lo) / (ay.hi - ay.lo) * ph; };

  const std::string clip_id =
      "clip" + std::to_string(fnv1a(title + "|" + x_label + "|" + y_label + "|" + std::to_string(series.size()) +
                                    "|" + px(width) + "|" + px(height)) %
                              1000000007ull);

  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(width) << "\" height=\"" << px(height)
      << "\" viewBox=\"0 0 " << px(width) << " " << px(height)
      << "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n";
  out << "<defs><clipPath id=\"" << clip_id << "\"><rect x=\"" << px(left) << "\" y=\"" << px(top)
      << "\" width=\"" << px(pw) << "\" height=\"" << px(ph) << "\"/></clipPath></defs>\n";
  out << "<rect x=\"0\" y=\"0\" width=\"" << px(width) << "\" height=\"" << px(height) << "\" fill=\"white\"/>\n";
  if (!title.empty())
    out << "<text x=\"" << px(left + pw / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\" "
        << "font-weight=\"bold\">" << escapeXml(title) << "</text>\n";

  // Grid and ticks.
  out << "<g stroke=\"#e4e4e4\" stroke-width=\"1\">\n";
  for (double t : ax.ticks)
    out << "<line x1=\"" << px(X(t)) << "\" y1=\"" << px(top) << "\" x2=\"" << px(X(t)) << "\" y2=\""
        << px(top + ph) << "\"/>\n";
  for (double t : ay.ticks)
    out << "<line x1=\"" << px(left) << "\" y1=\"" << px(Y(t)) << "\" x2=\"" << px(left + pw) << "\" y2=\""
        << px(Y(t)) << "\"/>\n";
  out << "</g>\n";

  out << "<g clip-path=\"url(#" << clip_id << ")\">\n";
  // Heat map.
  if (has_heat) {
    const auto& hm = *heat_map;
    const std::size_t nx = hm.x_edges.size() - 1, ny = hm.y_edges.size() - 1;
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        const std::size_t k = j * nx + i;
        if (k >= hm.values.size() || !std::isfinite(hm.values[k])) continue;
        const double x0 = X(std::min(hm.x_edges[i], hm.x_edges[i + 1]));
        const double x1 = X(std::max(hm.x_edges[i], hm.x_edges[i + 1]));
        const double y0 = Y(std::max(hm.y_edges[j], hm.y_edges[j + 1]));
        const double y1 = Y(std::min(hm.y_edges[j], hm.y_edges[j + 1]));
        out << "<rect x=\"" << px(x0) << "\" y=\"" << px(y0) << "\" width=\"" << px(x1 - x0) << "\" height=\""
            << px(y1 - y0) << "\" fill=\"" << colorOf(hm.values[k]) << "\"/>\n";
      }
  }
  // Bands.
  for (const auto& b : bands) {
    const std::string color = b.color.empty() ? "#888888" : b.color;
    double x0 = left, x1 = left + pw, y0 = top, y1 = top + ph;
    if (b.orientation == Band::x_range) {
      x0 = X(std::min(b.from, b.to));
      x1 = X(std::max(b.from, b.to));
    } else {
      y0 = Y(std::max(b.from, b.to));
      y1 = Y(std::min(b.from, b.to));
    }
    out << "<rect x=\"" << px(x0) << "\" y=\"" << px(y0) << "\" width=\"" << px(x1 - x0) << "\" height=\""
        << px(y1 - y0) << "\" fill=\"" << color << "\" fill-opacity=\"" << px(b.opacity) << "\"/>\n";
  }
  // Series.
  for (std::size_t si = 0; si < series.size(); ++si) {
    const auto& s = series[si];
    const std::string& color = series_colors[si];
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
        points += px(X(s.x[i])) + "," + px(Y(s.y[i]));
      }
      flush();
    }
    if (s.marker != Marker::none) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        const bool valued = i < s.values.size() && std::isfinite(s.values[i]);
        const std::string fill = valued ? colorOf(s.values[i]) : color;
        out << markerSvg(s.marker, X(s.x[i]), Y(s.y[i]), s.marker_size, fill, valued ? "#333333" : "white")
            << "\n";
      }
    }
  }
  // Reference lines.
  for (const auto& l : lines) {
    const std::string color = l.color.empty() ? "#444444" : l.color;
    double x0, x1, y0, y1;
    if (l.orientation == ReferenceLine::horizontal) {
      x0 = left, x1 = left + pw, y0 = y1 = Y(l.position);
    } else {
      y0 = top, y1 = top + ph, x0 = x1 = X(l.position);
    }
    out << "<line x1=\"" << px(x0) << "\" y1=\"" << px(y0) << "\" x2=\"" << px(x1) << "\" y2=\"" << px(y1)
        << "\" stroke=\"" << color << "\" stroke-width=\"" << px(l.width) << "\""
        << (l.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
  }
  out << "</g>\n";

  // Axes, tick labels, axis labels.
  out << "<rect x=\"" << px(left) << "\" y=\"" << px(top) << "\" width=\"" << px(pw) << "\" height=\"" << px(ph)
      << "\" fill=\"none\" stroke=\"#333333\" stroke-width=\"1\"/>\n";
  const double xstep = ax.ticks.size() > 1 ? ax.ticks[1] - ax.ticks[0] : 1.0;
  const double ystep = ay.ticks.size() > 1 ? ay.ticks[1] - ay.ticks[0] : 1.0;
  for (double t : ax.ticks) {
    out << "<line x1=\"" << px(X(t)) << "\" y1=\"" << px(top + ph) << "\" x2=\"" << px(X(t)) << "\" y2=\""
        << px(top + ph + 5) << "\" stroke=\"#333333\"/>";
    out << "<text x=\"" << px(X(t)) << "\" y=\"" << px(top + ph + 18) << "\" text-anchor=\"middle\">"
        << escapeXml(tickLabel(t, xstep)) << "</text>\n";
  }
  for (double t : ay.ticks) {
    out << "<line x1=\"" << px(left - 5) << "\" y1=\"" << px(Y(t)) << "\" x2=\"" << px(left) << "\" y2=\""
        << px(Y(t)) << "\" stroke=\"#333333\"/>";
    out << "<text x=\"" << px(left - 8) << "\" y=\"" << px(Y(t) + 4) << "\" text-anchor=\"end\">"
        << escapeXml(tickLabel(t, ystep)) << "</text>\n";
  }
  if (!x_label.empty())
    out << "<text x=\"" << px(left + pw / 2) << "\" y=\"" << px(top + ph + 40) << "\" text-anchor=\"middle\">"
        << escapeXml(x_label) << "</text>\n";
  if (!y_label.empty())
    out << "<text x=\"16\" y=\"" << px(top + ph / 2) << "\" text-anchor=\"middle\" transform=\"rotate(-90 16 "
        << px(top + ph / 2) << ")\">" << escapeXml(y_label) << "</text>\n";

  // Colour bar.
  double cursor = left + pw + 16;
  if (has_colorbar) {
    const double bar_w = 16, bar_top = top + 14, bar_h = std::min(ph - 14, 260.0);
    const int steps = 32;
    for (int i = 0; i < steps; ++i) {
      const double t = (i + 0.5) / steps;
      out << "<rect x=\"" << px(cursor) << "\" y=\"" << px(bar_top + bar_h * (1.0 - double(i + 1) / steps))
          << "\" width=\"" << px(bar_w) << "\" height=\"" << px(bar_h / steps + 0.5) << "\" fill=\""
          << scaleColor(t) << "\"/>\n";
    }
    out << "<rect x=\"" << px(cursor) << "\" y=\"" << px(bar_top) << "\" width=\"" << px(bar_w) << "\" height=\""
        << px(bar_h) << "\" fill=\"none\" stroke=\"#333333\"/>\n";
    const std::vector<double> cticks = niceTicks(vlo, vhi, 5);
    const double cstep = cticks.size() > 1 ? cticks[1] - cticks[0] : 1.0;
    for (double t : cticks) {
      if (t < vlo - 1e-12 * (vhi - vlo) || t > vhi + 1e-12 * (vhi - vlo)) continue;
      const double y = bar_top + bar_h * (1.0 - (t - vlo) / (vhi - vlo));
      out << "<text x=\"" << px(cursor + bar_w + 4) << "\" y=\"" << px(y + 4) << "\">"
          << escapeXml(tickLabel(t, cstep)) << "</text>\n";
    }
    if (!color_scale_label.empty())
      out << "<text x=\"" << px(cursor) << "\" y=\"" << px(top + 6) << "\">" << escapeXml(color_scale_label)
          << "</text>\n";
    cursor += colorbar_width;
  }

  // Legend.
  double ly = top + 12;
  for (const auto& e : legend) {
    const double x0 = cursor, x1 = cursor + 24, yc = ly;
    if (e.kind == LegendEntry::band) {
      out << "<rect x=\"" << px(x0) << "\" y=\"" << px(yc - 6) << "\" width=\"24\" height=\"12\" fill=\""
          << e.color << "\" fill-opacity=\"" << px(e.opacity) << "\"/>";
    } else {
      if (e.draw_line)
        out << "<line x1=\"" << px(x0) << "\" y1=\"" << px(yc) << "\" x2=\"" << px(x1) << "\" y2=\"" << px(yc)
            << "\" stroke=\"" << e.color << "\" stroke-width=\"2\""
            << (e.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>";
      out << markerSvg(e.marker, (x0 + x1) / 2, yc, 3.5, e.color, "white");
    }
    out << "<text x=\"" << px(x1 + 6) << "\" y=\"" << px(yc + 4) << "\">" << escapeXml(e.label) << "</text>\n";
    ly += 19;
  }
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
