// The SVG/HTML plotting helper: nice ticks, colour scale, escaping, and the elements a plot contains.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "arena/format/svg_plot.hpp"

#include "support/other_process.hpp"

namespace arena::plot {
namespace {

std::size_t count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t pos = haystack.find(needle); pos != std::string::npos; pos = haystack.find(needle, pos + 1)) ++n;
  return n;
}

TEST(SvgPlot, NiceTicksUseOneTwoFiveSteps) {
  EXPECT_EQ(niceTicks(0.0, 10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(niceTicks(-3.2, 7.9, 6), (std::vector<double>{-4, -2, 0, 2, 4, 6, 8}));
  EXPECT_EQ(niceTicks(0.0, 1.0, 4), (std::vector<double>{0, 0.25, 0.5, 0.75, 1.0}));
  const auto t = niceTicks(3102.0, 3102.0);  // degenerate range still gives two ticks around the value
  ASSERT_GE(t.size(), 2u);
  EXPECT_LE(t.front(), 3102.0);
  EXPECT_GE(t.back(), 3102.0);
}

TEST(SvgPlot, ScaleColorEndsAreViridisAndClamped) {
  EXPECT_EQ(scaleColor(0.0), "#440154");
  EXPECT_EQ(scaleColor(1.0), "#fde725");
  EXPECT_EQ(scaleColor(-5.0), "#440154");
  EXPECT_EQ(scaleColor(7.0), "#fde725");
}

TEST(SvgPlot, EscapesText) { EXPECT_EQ(escapeXml("a<b & \"c\"'"), "a&lt;b &amp; &quot;c&quot;&#39;"); }

TEST(SvgPlot, PlotContainsEveryLayerAndLegendEntry) {
  Plot p;
  p.title = "Bland & Altman";
  p.x_label = "mean (W)";
  p.y_label = "difference (W)";
  p.series.push_back(Series::markers("flights", {1, 2, 3}, {0.5, -0.5, 0.25}));
  p.series.push_back(Series::polyline("model", {0, 1, 2, 3}, {0, 1, std::nan(""), 3}));  // the NaN splits it
  p.lines.push_back(ReferenceLine::atY(0.1, "mean difference", "#d62728"));
  p.lines.push_back(ReferenceLine::atX(2.0, "", "", false));
  p.bands.push_back(Band::overX(1.5, 2.5, "ascent", "#2ca02c"));
  const std::string svg = p.svg();
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_NE(svg.find("Bland &amp; Altman"), std::string::npos);
  EXPECT_EQ(count(svg, "<circle"), 3u + 1u);   // three data markers and one legend marker
  EXPECT_EQ(count(svg, "<polyline"), 2u);      // the line broken at the NaN
  EXPECT_NE(svg.find(">mean difference<"), std::string::npos);
  EXPECT_NE(svg.find(">ascent<"), std::string::npos);
  EXPECT_NE(svg.find(">difference (W)<"), std::string::npos);
  // The same bytes from the same plot built in a fresh process (the study's plots are regenerated and compared).
  if (test::reportToParent(svg)) return;
  EXPECT_EQ(test::sameTestInAnotherProcess(), svg);
}

TEST(SvgPlot, HeatMapDrawsOneRectPerFiniteCellAndAColourBar) {
  Plot p;
  p.heat_map = HeatMap{{0, 1, 2, 3}, {0, 1}, {1.0, std::nan(""), 3.0}};
  p.color_scale_label = "energy (J)";
  const std::string svg = p.svg();
  // The two finite cells take the ends of the scale; the NaN cell is not drawn.
  EXPECT_EQ(count(svg, "\" fill=\"#440154\"/>"), 1u);
  EXPECT_EQ(count(svg, "\" fill=\"#fde725\"/>"), 1u);
  EXPECT_NE(svg.find(">energy (J)<"), std::string::npos);
}

TEST(SvgPlot, HtmlReportIsSelfContained) {
  HtmlReport page("Power <model>");
  page.addParagraph("36 flights");
  Plot p;
  p.series.push_back(Series::markers("", {0, 1}, {0, 1}));
  page.addPlot(p);
  const std::string html = page.html();
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<title>Power &lt;model&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://") , html.find("http://www.w3.org/2000/svg"));  // no external resource
}

}  // namespace
}  // namespace arena::plot
