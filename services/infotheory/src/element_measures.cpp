#include "showme/infotheory/element_measures.hpp"

#include <cmath>
#include <string>

#include "showme/core/error.hpp"

namespace showme::infotheory {

namespace {

void require_same_length(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b, const char* measure) {
  if (a.size() != b.size()) {
    throw InvalidInputError(std::string(measure) + ": windows of " + std::to_string(a.size()) + " and " +
                            std::to_string(b.size()) + " frames");
  }
}

}  // namespace

std::vector<Bin> axis_bins(std::span<const Eigen::Vector3d> positions, Axis axis, double quantum) {
  std::vector<Bin> bins;
  bins.reserve(positions.size());
  const auto index = static_cast<Eigen::Index>(axis);
  for (const Eigen::Vector3d& position : positions) {
    bins.push_back(quantize(position[index], quantum));
  }
  return bins;
}

double axis_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, std::span<const Axis> axes) {
  double squared = 0.0;
  for (const Axis axis : axes) {
    const auto index = static_cast<Eigen::Index>(axis);
    const double difference = a[index] - b[index];
    squared += difference * difference;
  }
  return std::sqrt(squared);
}

double average_distance(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b,
                        const InformationParameters& parameters) {
  require_same_length(a, b, "average distance");
  if (a.empty()) {
    throw InvalidInputError("average distance: empty window");
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sum += axis_distance(a[i], b[i], parameters.axes);
  }
  return sum / static_cast<double>(a.size());
}

}  // namespace showme::infotheory
