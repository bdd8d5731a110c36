// A hand that grasps an object from above covers the object's marker, so the object drops out of
// the pose stream exactly while it is carried. The robust mode bridges such a gap: when a hand was
// within reach of the object as it vanished and as it reappeared, and that hand was seen all the
// while, the object moved with the hand, held at an offset that changes smoothly between the two
// sightings. signals.csv never sees bridged poses; segmentation.json lists every bridge.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "showme/infotheory/signal_computer.hpp"

namespace showme::analysis {

// A hand's own gaps up to this many frames are interpolated before it carries anything, and for
// the robust mode's decisions (1 s at 30 Hz): a hand turning over the object it grasps, or
// blurred in a fast reach, may lose its marker for a moment too.
inline constexpr int kHandGapFrames = 30;

// The sighting right before or after a gap is often of a half-covered marker, and a tracker's
// pose of it can be centimetres off. Drops, at both edges of every gap (up to two sightings deep),
// a sighting farther than max(1 cm, 4 sqrt(6) x jitter_m) from the straight-line continuation of
// the third and fourth sightings from the gap, so that a still object does not seem to move as
// it is covered.
// Returns how many were dropped.
std::size_t drop_suspect_gap_edges(infotheory::Track& track, double jitter_m);

struct OcclusionBridge {
  std::string object;
  std::string hand;              // the hand that carried it; empty when it stayed put
  std::uint64_t first_frame{0};  // the first and last frames filled in
  std::uint64_t last_frame{0};
  friend bool operator==(const OcclusionBridge&, const OcclusionBridge&) = default;
};

// Fills, in `objects`, every gap of at least `minimum_gap_frames` missing frames between two
// sightings. Where the object vanished and reappeared is taken from the median of the few
// sightings next to the gap (the one right at it often saw a half-covered marker).
// - A hand known in every frame of the gap (its own gaps up to kHandGapFrames interpolated)
//   carried it when it came within `reach_m` of where the object vanished (its first visit
//   there: the pick-up) and later within `reach_m` of where it reappeared (its last visit there:
//   the put-down); of several, the nearest over both. The object stays put until the hand's
//   nearest approach at the pick-up, moves as the hand's pose times a grip that changes smoothly
//   (linearly, by slerp) from the grip at pick-up to the grip at put-down, and stays put from
//   the nearest approach at the put-down on.
// - An object that reappears within `still_m` of where it vanished counts as carried only when
//   that hand also went out of reach of it for at least `minimum_gap_frames` with no hand in
//   reach meanwhile (nothing else would have hidden it: it was taken away and put back).
//   Otherwise it lay covered where it was: the two poses are interpolated
//   (OcclusionBridge::hand empty).
// - Else the gap stays empty, as do gaps at the start of a track.
// A track that ends at least `minimum_gap_frames` early is filled to the end:
// - when the object moved with a hand in reach as it vanished (carried out of sight: into a box,
//   behind something), it is carried at its last grip until that hand first slows to a put-down
//   (0.05 m/s, speeds at `frame_rate_hz`) and left there;
// - when it lay still, it was taken away if a hand then visited it and went out of reach for at
//   least `minimum_gap_frames` with nothing else near enough to hide it (carried from the hand's
//   nearest approach to its first put-down after), else it stays where it lay (covered for good).
[[nodiscard]] std::vector<OcclusionBridge> bridge_hand_occlusions(std::vector<infotheory::NamedTrack>& objects,
                                                                  const std::vector<infotheory::NamedTrack>& hands,
                                                                  double reach_m, double still_m,
                                                                  int minimum_gap_frames, double frame_rate_hz);

}  // namespace showme::analysis
