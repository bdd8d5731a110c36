// Line charts as self-contained SVG for the visual report: curves over frames, horizontal
// threshold lines, shaded spans (phases), drawn without any script or network access.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace showme::report {

struct ChartPoint {
  double x{0.0};
  double y{0.0};
};

struct ChartSeries {
  std::string label;
  std::string colour;  // any CSS colour
  std::vector<ChartPoint> points;
  bool right_axis{false};  // drawn against the right-hand axis (a second unit, e.g. bits)
};

struct ChartThreshold {
  std::string label;
  double value{0.0};
  std::string colour;
  bool right_axis{false};
};

struct ChartSpan {
  std::string label;
  double from{0.0};
  double to{0.0};
  std::string colour;
};

struct Chart {
  std::string title;
  std::string x_label;
  std::string left_label;
  std::string right_label;
  std::vector<ChartSeries> series;
  std::vector<ChartThreshold> thresholds;
  std::vector<ChartSpan> spans;
  double width{900.0};
  double height{260.0};
};

// How many points a curve keeps for display at most: a five-minute demonstration has 9000
// frames, more than a chart is pixels wide.
inline constexpr std::size_t kMaxDisplayPoints = 1200;

// Fewer points drawing the same picture: the first and last, and the lowest and highest of each
// bucket in order. The data themselves are never decimated (signals.csv keeps every frame).
[[nodiscard]] std::vector<ChartPoint> decimate_for_display(const std::vector<ChartPoint>& points,
                                                           std::size_t max_points = kMaxDisplayPoints);

// The chart as one <svg> element. Its data ranges are in data-x-min, data-x-max, data-left-min,
// data-left-max, data-right-min and data-right-max, and each curve is a <polyline> with
// data-series="<label>", so a reader (or a test) can map pixels back to values. Points that are
// not finite break the curve. The legend above the plot has a stroke per curve, then a swatch
// per kind of span (<g class="span-legend" data-span="<label>">), in the order they first occur.
[[nodiscard]] std::string to_svg(const Chart& chart);

// Text escaped for HTML and SVG content and attributes.
[[nodiscard]] std::string escape_markup(const std::string& text);

}  // namespace showme::report
