#include "showme/core/primitive.hpp"

#include <fmt/format.h>

namespace showme {

std::string primitive_notation(const Primitive& primitive) {
  switch (primitive.type) {
    case PrimitiveType::kMoveTo:
      return primitive.object.empty() ? fmt::format("move_to({})", primitive.target)
                                      : fmt::format("move_to({}, {})", primitive.object, primitive.target);
    case PrimitiveType::kGrasp:
      return fmt::format("grasp({})", primitive.object);
    case PrimitiveType::kRelease:
      return fmt::format("release({})", primitive.object);
    case PrimitiveType::kMovePattern:
      return fmt::format("move_pattern({}, {})", primitive.object, primitive.target);
    case PrimitiveType::kMoveAway:
      return fmt::format("move_away({})", primitive.object);
  }
  return "unknown primitive";
}

}  // namespace showme
