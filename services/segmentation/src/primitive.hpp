// The mapping from an activity's interaction units to primitives, from the differences of
// consecutive representative graphs: an HO that starts gives move_to(o), grasp(o); a static OO
// that starts, move_to(o, bg) and a move_pattern when the unit is complex; an HO that ends,
// release(o), after a move_away(o) when no background object was near (docs/algorithm.md,
// "Primitives").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "interaction_unit.hpp"
#include "showme/core/pose.hpp"
#include "showme/core/primitive.hpp"
#include "showme/segmentation/segmentation_parameters.hpp"
#include "showme/segmentation/task_segmenter.hpp"

namespace showme::segmentation::detail {

// Appends the primitives of each transition between consecutive units of one activity.
class PrimitiveMapper {
 public:
  PrimitiveMapper(const PoseLookup& pose_of, const SegmentationParameters& parameters)
      : pose_of_(pose_of), parameters_(parameters) {}

  // `previous` is the unit before `effect` (nullptr: start of the demonstration, or an idle unit).
  // Throws showme::Error when a pose a primitive needs is missing.
  void add_transition(const UnitDraft* previous, const UnitDraft* effect, std::vector<Primitive>& primitives) const;

 private:
  [[nodiscard]] std::optional<Pose> pose(const std::string& element, std::uint64_t frame) const;
  // Pose of `element` w.r.t. `reference` at `frame`.
  [[nodiscard]] std::optional<Pose> relative(const std::string& element, const std::string& reference,
                                             std::uint64_t frame) const;
  [[nodiscard]] std::vector<Pose> pattern(const UnitDraft& unit, const std::string& object,
                                          const std::string& background) const;

  const PoseLookup& pose_of_;
  const SegmentationParameters& parameters_;
};

}  // namespace showme::segmentation::detail
