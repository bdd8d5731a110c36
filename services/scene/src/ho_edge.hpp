// The HO edge of frame k for one hand: the nearest object within d_ho that the hand manipulates
// (MI_ho above epsilon) or, after a manipulation, still holds (contact-only); no HO, no graph
// (docs/algorithm.md, "HO edges").
#pragma once

#include <cstddef>

#include "hand_state.hpp"

namespace showme::scene::detail {

// MI above epsilon. Robust mode: and the object moves at all.
[[nodiscard]] bool manipulated(const HandContext& context, std::size_t object, const PairMeasures& measures,
                               Frame frame);

// Decides next.held, next.ho_type and next.unity (the unity of `previous` continues while the HO
// is with any of its members) and sets ho_object to the object whose HO qualified. False when
// the hand has no HO at `frame`.
[[nodiscard]] bool find_hand_object(const HandContext& context, const HandState& previous, Frame frame, HandState& next,
                                    std::size_t& ho_object);

}  // namespace showme::scene::detail
