#include "showme/evaluation/interaction_confusion.hpp"

#include <algorithm>

namespace showme::evaluation {
namespace {

std::size_t index_of(InteractionClass interaction) { return static_cast<std::size_t>(interaction); }

void raise(std::vector<InteractionClass>& classes, std::uint64_t start, std::uint64_t end,
           InteractionClass interaction) {
  for (auto frame = start; frame <= end && frame < classes.size(); ++frame) {
    classes[frame] = std::max(classes[frame], interaction);
  }
}

// The background objects an activity places its object on or moves it along.
std::vector<std::string> backgrounds_of(const Activity& activity) {
  std::vector<std::string> backgrounds;
  for (const auto& primitive : activity.primitives) {
    const bool placement = (primitive.type == PrimitiveType::kMoveTo && !primitive.object.empty()) ||
                           primitive.type == PrimitiveType::kMovePattern;
    if (placement && std::find(backgrounds.begin(), backgrounds.end(), primitive.target) == backgrounds.end()) {
      backgrounds.push_back(primitive.target);
    }
  }
  return backgrounds;
}

}  // namespace

std::string_view to_string(InteractionClass interaction) {
  switch (interaction) {
    case InteractionClass::kIdle:
      return "idle";
    case InteractionClass::kHO:
      return "HO";
    case InteractionClass::kHOO:
      return "HOO";
  }
  return "?";
}

std::vector<InteractionClass> frame_classes(const Segmentation& segmentation, std::uint64_t frames,
                                            const NearBackground& near_background) {
  std::vector<InteractionClass> classes(frames, InteractionClass::kIdle);
  for (const auto& activity : segmentation.activities) {
    if (activity.units.empty()) {
      raise(classes, activity.start_frame, activity.end_frame, InteractionClass::kHO);
      const auto backgrounds = near_background ? backgrounds_of(activity) : std::vector<std::string>{};
      for (auto frame = activity.start_frame; !backgrounds.empty() && frame <= activity.end_frame && frame < frames;
           ++frame) {
        const bool near = std::any_of(backgrounds.begin(), backgrounds.end(), [&](const std::string& background) {
          return near_background(activity.object, background, frame);
        });
        if (near) raise(classes, frame, frame, InteractionClass::kHOO);
      }
      continue;
    }
    for (const auto& unit : activity.units) {
      switch (unit.kind) {
        case UnitKind::kIdle:
          break;
        case UnitKind::kHO:
          raise(classes, unit.start_frame, unit.end_frame, InteractionClass::kHO);
          break;
        case UnitKind::kHOO:
          raise(classes, unit.start_frame, unit.end_frame, InteractionClass::kHOO);
          break;
      }
    }
  }
  return classes;
}

void ConfusionTable::add(const Segmentation& expected, const Segmentation& got, const NearBackground& near_background) {
  const auto frames = std::max(expected.frames, got.frames);
  const auto truth = frame_classes(expected, frames, near_background);
  const auto found = frame_classes(got, frames);
  for (std::uint64_t frame = 0; frame < frames; ++frame) add(truth[frame], found[frame]);
}

void ConfusionTable::add(InteractionClass expected, InteractionClass got, std::uint64_t frames) {
  counts_[index_of(expected)][index_of(got)] += frames;
}

void ConfusionTable::merge(const ConfusionTable& other) {
  for (std::size_t i = 0; i < kInteractionClassCount; ++i) {
    for (std::size_t j = 0; j < kInteractionClassCount; ++j) counts_[i][j] += other.counts_[i][j];
  }
}

std::uint64_t ConfusionTable::count(InteractionClass expected, InteractionClass got) const {
  return counts_[index_of(expected)][index_of(got)];
}

std::uint64_t ConfusionTable::total() const {
  std::uint64_t sum = 0;
  for (const auto& row : counts_) {
    for (const auto value : row) sum += value;
  }
  return sum;
}

double ConfusionTable::accuracy() const {
  const auto all = total();
  if (all == 0) return 0.0;
  std::uint64_t diagonal = 0;
  for (std::size_t i = 0; i < kInteractionClassCount; ++i) diagonal += counts_[i][i];
  return static_cast<double>(diagonal) / static_cast<double>(all);
}

double ConfusionTable::row_fraction(InteractionClass expected, InteractionClass got) const {
  std::uint64_t row = 0;
  for (const auto value : counts_[index_of(expected)]) row += value;
  return row == 0 ? 0.0 : static_cast<double>(count(expected, got)) / static_cast<double>(row);
}

}  // namespace showme::evaluation
