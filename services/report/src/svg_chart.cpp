#include "showme/report/svg_chart.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace showme::report {
namespace {

constexpr double kLeftMargin = 60.0;
constexpr double kRightMargin = 60.0;
constexpr double kTopMargin = 28.0;
constexpr double kBottomMargin = 40.0;

struct Range {
  double low{std::numeric_limits<double>::infinity()};
  double high{-std::numeric_limits<double>::infinity()};
  void add(double value) {
    if (!std::isfinite(value)) return;
    low = std::min(low, value);
    high = std::max(high, value);
  }
  // A range to draw: empty becomes [0, 1], a single value gets room around it.
  [[nodiscard]] Range drawable(bool from_zero) const {
    Range range = *this;
    if (!std::isfinite(range.low)) return {0.0, 1.0};
    if (from_zero) range.low = std::min(range.low, 0.0);
    if (range.high - range.low < 1e-12) range.high = range.low + 1.0;
    range.high += 0.05 * (range.high - range.low);
    return range;
  }
};

}  // namespace

std::string escape_markup(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&#39;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

std::vector<ChartPoint> decimate_for_display(const std::vector<ChartPoint>& points, std::size_t max_points) {
  if (points.size() <= max_points || max_points < 4) return points;
  const std::size_t buckets = (max_points - 2) / 2;
  std::vector<ChartPoint> kept{points.front()};
  const double per_bucket = static_cast<double>(points.size() - 2) / static_cast<double>(buckets);
  for (std::size_t b = 0; b < buckets; ++b) {
    const auto first = 1 + static_cast<std::size_t>(std::floor(static_cast<double>(b) * per_bucket));
    const auto last =
        std::min(points.size() - 1, 1 + static_cast<std::size_t>(std::floor(static_cast<double>(b + 1) * per_bucket)));
    if (first >= last) continue;
    const auto [low, high] = std::minmax_element(
        points.begin() + static_cast<std::ptrdiff_t>(first), points.begin() + static_cast<std::ptrdiff_t>(last),
        [](const ChartPoint& left, const ChartPoint& right) { return left.y < right.y; });
    // In the order they come, so the curve still runs forward.
    if (low < high) {
      kept.push_back(*low);
      kept.push_back(*high);
    } else if (high < low) {
      kept.push_back(*high);
      kept.push_back(*low);
    } else {
      kept.push_back(*low);
    }
  }
  kept.push_back(points.back());
  return kept;
}

std::string to_svg(const Chart& chart) {
  Range x_range, left_range, right_range;
  for (const auto& series : chart.series) {
    for (const auto& point : series.points) {
      x_range.add(point.x);
      (series.right_axis ? right_range : left_range).add(point.y);
    }
  }
  for (const auto& threshold : chart.thresholds) (threshold.right_axis ? right_range : left_range).add(threshold.value);
  for (const auto& span : chart.spans) {
    x_range.add(span.from);
    x_range.add(span.to);
  }
  const Range x = x_range.drawable(false);
  const Range left = left_range.drawable(true);
  const Range right = right_range.drawable(true);
  const bool has_right = std::isfinite(right_range.low);
  const double plot_width = chart.width - kLeftMargin - kRightMargin;
  const double plot_height = chart.height - kTopMargin - kBottomMargin;
  const auto px = [&](double value) { return kLeftMargin + (value - x.low) / (x.high - x.low) * plot_width; };
  const auto py = [&](double value, bool on_right) {
    const Range& range = on_right ? right : left;
    return kTopMargin + plot_height - (value - range.low) / (range.high - range.low) * plot_height;
  };

  std::string svg = fmt::format(
      R"svg(<svg xmlns="http://www.w3.org/2000/svg" class="chart" width="{:.0f}" height="{:.0f}" viewBox="0 0 {:.0f} {:.0f}" )svg"
      R"svg(data-x-min="{}" data-x-max="{}" data-left-min="{}" data-left-max="{}" data-right-min="{}" data-right-max="{}" )svg"
      R"svg(data-plot="{} {} {} {}">)svg",
      chart.width, chart.height, chart.width, chart.height, x.low, x.high, left.low, left.high, right.low, right.high,
      kLeftMargin, kTopMargin, plot_width, plot_height);
  svg += fmt::format(R"svg(<text x="{}" y="18" font-size="14" font-weight="bold">{}</text>)svg", kLeftMargin,
                     escape_markup(chart.title));
  for (const auto& span : chart.spans) {
    svg += fmt::format(
        R"svg(<rect x="{:.2f}" y="{}" width="{:.2f}" height="{}" fill="{}" fill-opacity="0.25"><title>{}</title></rect>)svg",
        px(span.from), kTopMargin, std::max(0.5, px(span.to) - px(span.from)), plot_height, escape_markup(span.colour),
        escape_markup(span.label));
  }
  svg += fmt::format(R"svg(<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#888"/>)svg", kLeftMargin,
                     kTopMargin, plot_width, plot_height);
  for (int tick = 0; tick <= 4; ++tick) {
    const double fraction = tick / 4.0;
    const double y = kTopMargin + plot_height * (1.0 - fraction);
    svg += fmt::format(R"svg(<text x="{}" y="{:.1f}" font-size="10" text-anchor="end">{:.3g}</text>)svg",
                       kLeftMargin - 4, y + 3, left.low + fraction * (left.high - left.low));
    if (has_right) {
      svg += fmt::format(R"svg(<text x="{}" y="{:.1f}" font-size="10">{:.3g}</text>)svg", kLeftMargin + plot_width + 4,
                         y + 3, right.low + fraction * (right.high - right.low));
    }
    const double xv = x.low + fraction * (x.high - x.low);
    svg += fmt::format(R"svg(<text x="{:.1f}" y="{}" font-size="10" text-anchor="middle">{:.0f}</text>)svg", px(xv),
                       kTopMargin + plot_height + 14, xv);
  }
  svg += fmt::format(R"svg(<text x="{:.1f}" y="{}" font-size="11" text-anchor="middle">{}</text>)svg",
                     kLeftMargin + plot_width / 2, chart.height - 6, escape_markup(chart.x_label));
  svg += fmt::format(
      R"svg(<text x="12" y="{:.1f}" font-size="11" transform="rotate(-90 12 {:.1f})" text-anchor="middle">{}</text>)svg",
      kTopMargin + plot_height / 2, kTopMargin + plot_height / 2, escape_markup(chart.left_label));
  if (!chart.right_label.empty()) {
    const double rx = chart.width - 10;
    svg += fmt::format(
        R"svg(<text x="{:.1f}" y="{:.1f}" font-size="11" transform="rotate(90 {:.1f} {:.1f})" text-anchor="middle">{}</text>)svg",
        rx, kTopMargin + plot_height / 2, rx, kTopMargin + plot_height / 2, escape_markup(chart.right_label));
  }
  for (const auto& threshold : chart.thresholds) {
    const double y = py(threshold.value, threshold.right_axis);
    svg += fmt::format(
        R"svg(<line x1="{}" x2="{}" y1="{:.2f}" y2="{:.2f}" stroke="{}" stroke-dasharray="5 4"><title>{}</title></line>)svg",
        kLeftMargin, kLeftMargin + plot_width, y, y, escape_markup(threshold.colour), escape_markup(threshold.label));
  }
  double legend_x = kLeftMargin + 220;
  for (const auto& series : chart.series) {
    // A curve breaks where a value is missing (a pair without a measure at that frame).
    std::vector<std::string> runs{""};
    for (const auto& point : decimate_for_display(series.points)) {
      if (!std::isfinite(point.y) || !std::isfinite(point.x)) {
        if (!runs.back().empty()) runs.emplace_back();
        continue;
      }
      runs.back() += fmt::format("{:.2f},{:.2f} ", px(point.x), py(point.y, series.right_axis));
    }
    for (const auto& run : runs) {
      if (run.empty()) continue;
      svg += fmt::format(R"svg(<polyline data-series="{}" fill="none" stroke="{}" stroke-width="1.5" points="{}"/>)svg",
                         escape_markup(series.label), escape_markup(series.colour), run);
    }
    svg += fmt::format(
        R"svg(<line x1="{:.0f}" x2="{:.0f}" y1="14" y2="14" stroke="{}" stroke-width="3"/><text x="{:.0f}" y="18" font-size="11">{}</text>)svg",
        legend_x, legend_x + 16, escape_markup(series.colour), legend_x + 20, escape_markup(series.label));
    legend_x += 30 + 7.0 * static_cast<double>(series.label.size());
  }
  // The shading's key, a swatch per kind of span, as the curves' is a stroke per curve.
  std::vector<const ChartSpan*> kinds;
  for (const auto& span : chart.spans) {
    const bool known = std::any_of(kinds.begin(), kinds.end(), [&](const ChartSpan* kind) {
      return kind->label == span.label && kind->colour == span.colour;
    });
    if (!known) kinds.push_back(&span);
  }
  for (const ChartSpan* kind : kinds) {
    svg += fmt::format(
        R"svg(<g class="span-legend" data-span="{}"><rect x="{:.0f}" y="8" width="16" height="10" fill="{}" fill-opacity="0.25" stroke="{}" stroke-width="0.5"/><text x="{:.0f}" y="18" font-size="11">{}</text></g>)svg",
        escape_markup(kind->label), legend_x, escape_markup(kind->colour), escape_markup(kind->colour), legend_x + 20,
        escape_markup(kind->label));
    legend_x += 30 + 7.0 * static_cast<double>(kind->label.size());
  }
  return svg + "</svg>";
}

}  // namespace showme::report
