// The OO relations of frame k for one hand. Dynamic OO: objects near the held one that share
// information with it and move the same way join it in a moving unity. Static OO: the nearest
// remaining object within d_oo is the background, significant or temporary
// (docs/algorithm.md, "OO edges").
#pragma once

#include "hand_state.hpp"

namespace showme::scene::detail {

// Adds to next.unity the objects that move with the held one (a manipulation HO only); a third
// member or more also needs positive co-information with the others.
void grow_unity(const HandContext& context, const HandState& previous, Frame frame, HandState& next);

// Decides next.background and next.oo_type: a significant OO stays significant as long as it is
// the OO, i.e. until its distance reaches d_oo or another object is nearer.
void find_background(const HandContext& context, const HandState& previous, Frame frame, HandState& next);

}  // namespace showme::scene::detail
