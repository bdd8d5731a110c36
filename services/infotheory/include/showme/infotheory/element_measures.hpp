// Bins and distances of two elements over one window, computed from scratch from their positions
// (docs/algorithm.md, "Quantisation", "Distances"): the reference for the sliding PairWindow and
// the tool for one-off questions.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/quantization.hpp"

namespace showme::infotheory {

// Bins of one coordinate of a window of positions.
[[nodiscard]] std::vector<Bin> axis_bins(std::span<const Eigen::Vector3d> positions, Axis axis, double quantum);

// Euclidean distance over the given axes only (the table plane by default).
[[nodiscard]] double axis_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, std::span<const Axis> axes);

// Mean of axis_distance over the window, summed oldest frame first (the order PairWindow uses,
// so both give the same bits and hence the same h_d bins).
[[nodiscard]] double average_distance(std::span<const Eigen::Vector3d> a, std::span<const Eigen::Vector3d> b,
                                      const InformationParameters& parameters);

}  // namespace showme::infotheory
