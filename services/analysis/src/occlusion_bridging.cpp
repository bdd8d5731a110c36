#include "showme/analysis/occlusion_bridging.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "showme/infotheory/gap_filler.hpp"

namespace showme::analysis {
namespace {

struct Gap {
  std::size_t before;  // the last sighting before the gap
  std::size_t after;   // the first sighting after it
};

std::vector<Gap> inner_gaps(const infotheory::Track& track, int minimum_gap_frames) {
  std::vector<Gap> gaps;
  std::optional<std::size_t> last_seen;
  for (std::size_t frame = 0; frame < track.size(); ++frame) {
    if (!track[frame]) continue;
    if (last_seen && frame - *last_seen - 1 >= static_cast<std::size_t>(minimum_gap_frames))
      gaps.push_back({*last_seen, frame});
    last_seen = frame;
  }
  return gaps;
}

bool known_throughout(const infotheory::Track& hand, const Gap& gap) {
  if (gap.after >= hand.size()) return false;
  for (std::size_t frame = gap.before; frame <= gap.after; ++frame) {
    if (!hand[frame]) return false;
  }
  return true;
}

// Where an object lay as it vanished (or reappeared): the component-wise median position of up
// to kAnchorSightings sightings next to the gap, with the orientation of the sighting nearest it.
// The sighting next to an occlusion is the least trustworthy: its marker was half covered a
// frame later, and a tracker's pose of it can be centimetres off.
constexpr std::size_t kAnchorSightings = 5;

Pose anchor_pose(const infotheory::Track& track, const Gap& gap, bool before) {
  std::vector<std::size_t> frames;
  if (before) {
    for (std::size_t frame = gap.before + 1; frame-- > 0 && frames.size() < kAnchorSightings;) {
      if (track[frame]) frames.push_back(frame);
    }
  } else {
    for (std::size_t frame = gap.after; frame < track.size() && frames.size() < kAnchorSightings; ++frame) {
      if (track[frame]) frames.push_back(frame);
    }
  }
  Eigen::Vector3d median;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> values;
    for (const auto frame : frames) values.push_back(track[frame]->position[axis]);
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
    median[axis] = values[values.size() / 2];
  }
  const auto nearest = *std::min_element(frames.begin(), frames.end(), [&](std::size_t a, std::size_t b) {
    return (track[a]->position - median).norm() < (track[b]->position - median).norm();
  });
  return Pose{median, track[nearest]->orientation};
}

// The runs of gap frames in which the hand is seen within `reach_m` of `point`, as [first, last].
std::vector<std::pair<std::size_t, std::size_t>> visits(const infotheory::Track& hand, const Gap& gap,
                                                        const Eigen::Vector3d& point, double reach_m) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t frame = gap.before + 1; frame < gap.after && frame < hand.size(); ++frame) {
    if (!hand[frame] || (hand[frame]->position - point).norm() > reach_m) continue;
    if (!runs.empty() && runs.back().second + 1 == frame) {
      runs.back().second = frame;
    } else {
      runs.emplace_back(frame, frame);
    }
  }
  return runs;
}

// The frame of a run where the hand comes nearest `point`.
std::size_t nearest_in(const infotheory::Track& hand, std::pair<std::size_t, std::size_t> run,
                       const Eigen::Vector3d& point) {
  std::size_t best = run.first;
  for (std::size_t frame = run.first; frame <= run.second; ++frame) {
    if ((hand[frame]->position - point).norm() < (hand[best]->position - point).norm()) best = frame;
  }
  return best;
}

// A hand that carried the object through the gap: the frames of its nearest approach at the
// pick-up (its first visit to where the object vanished) and at the put-down (its last visit to
// where it reappeared), and how near it came at both together.
struct Carry {
  const infotheory::NamedTrack* hand{nullptr};
  std::size_t pick{0};
  std::size_t place{0};
  double nearness{std::numeric_limits<double>::infinity()};
};

std::optional<Carry> carry_by(const infotheory::NamedTrack& hand, const Gap& gap, const Pose& vanished,
                              const Pose& reappeared, double reach_m) {
  const auto at_vanish = visits(hand.track, gap, vanished.position, reach_m);
  const auto at_reappear = visits(hand.track, gap, reappeared.position, reach_m);
  if (at_vanish.empty() || at_reappear.empty()) return std::nullopt;
  const std::size_t pick = nearest_in(hand.track, at_vanish.front(), vanished.position);
  const std::size_t place = nearest_in(hand.track, at_reappear.back(), reappeared.position);
  if (pick >= place) return std::nullopt;
  const double nearness = (hand.track[pick]->position - vanished.position).norm() +
                          (hand.track[place]->position - reappeared.position).norm();
  return Carry{&hand, pick, place, nearness};
}

// What lies this much (m) higher than a spot may cover it; lower, it is what the object rests on.
constexpr double kCoverHeight = 0.01;

// No element but `object` and `hand` within `reach_m` of `spot` and above it in frames [from,
// to): nothing else could have hidden the object there (a hand over it, an object put on it).
bool nothing_else_near(const std::vector<infotheory::NamedTrack>& hands,
                       const std::vector<infotheory::NamedTrack>& objects, const std::string& object,
                       const std::string& hand, std::size_t from, std::size_t to, const Eigen::Vector3d& spot,
                       double reach_m) {
  for (std::size_t frame = from; frame < to; ++frame) {
    for (const auto* elements : {&hands, &objects}) {
      for (const auto& other : *elements) {
        if (other.name == object || other.name == hand || frame >= other.track.size() || !other.track[frame]) continue;
        const Eigen::Vector3d& position = other.track[frame]->position;
        if ((position - spot).norm() <= reach_m && position.z() > spot.z() + kCoverHeight) return false;
      }
    }
  }
  return true;
}

// An object that reappears where it vanished either lay covered there or was taken away and put
// back. It was taken away when a hand visited it, then went out of reach, and came back, and while
// that hand was away for at least `minimum_frames` nothing else was near enough to hide it.
bool taken_and_returned(const infotheory::NamedTrack& hand, const std::vector<infotheory::NamedTrack>& hands,
                        const std::vector<infotheory::NamedTrack>& objects, const std::string& object, const Gap& gap,
                        const Eigen::Vector3d& spot, double reach_m, int minimum_frames) {
  const auto runs = visits(hand.track, gap, spot, reach_m);
  if (runs.size() < 2) return false;
  const std::size_t away_from = runs.front().second + 1;
  const std::size_t away_to = runs.back().first;  // exclusive
  if (away_to < away_from + static_cast<std::size_t>(minimum_frames)) return false;
  return nothing_else_near(hands, objects, object, hand.name, away_from, away_to, spot, reach_m);
}

// A hand putting something down slows to this (m/s) as it lets go.
constexpr double kPutDownSpeed = 0.05;
// Speeds are taken over this many frames either side.
constexpr std::size_t kSpeedSpan = 2;

// The first frame from `from` on at which the hand moves no faster than kPutDownSpeed, or
// nothing when it never does while it is seen.
std::optional<std::size_t> first_put_down(const infotheory::Track& hand, std::size_t from, double frame_rate_hz) {
  for (std::size_t frame = std::max(from, kSpeedSpan); frame + kSpeedSpan < hand.size(); ++frame) {
    if (!hand[frame - kSpeedSpan] || !hand[frame + kSpeedSpan]) return std::nullopt;  // the hand is lost too
    const double speed = (hand[frame + kSpeedSpan]->position - hand[frame - kSpeedSpan]->position).norm() /
                         static_cast<double>(2 * kSpeedSpan);
    if (speed * frame_rate_hz <= kPutDownSpeed) return frame;
  }
  return std::nullopt;
}

// Fills frames (`from`, end) of the track: still until `pick`, then carried by the hand at `grip`
// until `put_down`, then left where the hand put it.
void carry_to_the_end(infotheory::Track& track, const infotheory::Track& hand, std::size_t from, std::size_t pick,
                      std::size_t put_down, const Pose& lay, const Eigen::Isometry3d& grip) {
  const Pose placed = Pose::from_isometry(hand[put_down]->to_isometry() * grip);
  for (std::size_t frame = from + 1; frame < track.size(); ++frame) {
    if (frame <= pick) {
      track[frame] = lay;
    } else {
      track[frame] = frame <= put_down ? Pose::from_isometry(hand[frame]->to_isometry() * grip) : placed;
    }
  }
}

// An object out of sight for good (into a box, behind a wall, under something):
// - moving with a hand in reach as it vanished, it was carried out of sight and left where that
//   hand first slowed to a put-down, at the grip of its last sighting;
// - lying still as it vanished, it was taken away when a hand then visited it and went out of
//   reach, nothing else near enough to hide it meanwhile (carried from the hand's nearest
//   approach to its first put-down out of reach); else something was put over it and it stays
//   where it lay.
// Nothing when no hand explains a moving object's end.
std::optional<OcclusionBridge> bridge_carried_out_of_sight(infotheory::NamedTrack& object,
                                                           const std::vector<infotheory::NamedTrack>& carriers,
                                                           const std::vector<infotheory::NamedTrack>& objects,
                                                           double reach_m, double still_m, int minimum_gap_frames,
                                                           double frame_rate_hz) {
  auto& track = object.track;
  std::optional<std::size_t> last;
  std::vector<std::size_t> recent;
  for (std::size_t frame = track.size(); frame-- > 0 && recent.size() <= kAnchorSightings;) {
    if (!track[frame]) continue;
    if (!last) last = frame;
    recent.push_back(frame);
  }
  if (!last || recent.size() <= kAnchorSightings) return std::nullopt;
  if (track.size() - *last - 1 < static_cast<std::size_t>(minimum_gap_frames)) return std::nullopt;
  const Pose seen_last = *track[*last];
  const Gap end{*last, track.size()};
  if ((seen_last.position - track[recent.back()]->position).norm() <= still_m) {
    const Pose lay = anchor_pose(track, end, true);
    for (const auto& hand : carriers) {
      const auto runs = visits(hand.track, end, lay.position, reach_m);
      if (runs.empty()) continue;
      const std::size_t away_from = runs.front().second + 1;
      const std::size_t away_to = runs.size() > 1 ? runs[1].first : track.size();
      if (away_to < away_from + static_cast<std::size_t>(minimum_gap_frames)) continue;
      if (!nothing_else_near(carriers, objects, object.name, hand.name, away_from, away_to, lay.position, reach_m))
        continue;
      const std::size_t pick = nearest_in(hand.track, runs.front(), lay.position);
      const auto put_down = first_put_down(hand.track, away_from, frame_rate_hz);
      if (!put_down) continue;
      const Eigen::Isometry3d grip = hand.track[pick]->to_isometry().inverse() * lay.to_isometry();
      carry_to_the_end(track, hand.track, *last, pick, *put_down, lay, grip);
      return OcclusionBridge{object.name, hand.name, *last + 1, track.size() - 1};
    }
    for (std::size_t frame = *last + 1; frame < track.size(); ++frame) track[frame] = lay;
    return OcclusionBridge{object.name, "", *last + 1, track.size() - 1};
  }
  for (const auto& hand : carriers) {
    const auto& h = hand.track;
    if (*last >= h.size() || !h[*last] || (h[*last]->position - seen_last.position).norm() > reach_m) continue;
    const auto put_down = first_put_down(h, *last, frame_rate_hz);
    if (!put_down) continue;
    const Eigen::Isometry3d grip = h[*last]->to_isometry().inverse() * seen_last.to_isometry();
    carry_to_the_end(track, h, *last, *last, *put_down, seen_last, grip);
    return OcclusionBridge{object.name, hand.name, *last + 1, track.size() - 1};
  }
  return std::nullopt;
}

}  // namespace

std::size_t drop_suspect_gap_edges(infotheory::Track& track, double jitter_m) {
  constexpr double kMinDeviation = 0.01;
  const double limit = std::max(kMinDeviation, 4.0 * std::sqrt(6.0) * jitter_m);
  const auto seen = [&track](std::ptrdiff_t frame) {
    return frame >= 0 && frame < static_cast<std::ptrdiff_t>(track.size()) &&
           track[static_cast<std::size_t>(frame)].has_value();
  };
  const auto position = [&track](std::ptrdiff_t frame) -> const Eigen::Vector3d& {
    return track[static_cast<std::size_t>(frame)]->position;
  };
  // Edges of the gaps as they are now (a drop widens a gap; the inner sightings are judged next).
  std::vector<std::pair<std::ptrdiff_t, std::ptrdiff_t>> edges;  // (edge frame, direction into the track)
  for (std::ptrdiff_t frame = 0; frame < static_cast<std::ptrdiff_t>(track.size()); ++frame) {
    if (!seen(frame)) continue;
    if (frame > 0 && !seen(frame - 1)) edges.emplace_back(frame, 1);  // the first sighting after a gap
    if (frame + 1 < static_cast<std::ptrdiff_t>(track.size()) && !seen(frame + 1))
      edges.emplace_back(frame, -1);  // the last before one
  }
  std::size_t dropped = 0;
  for (const auto& [edge, inward] : edges) {
    // The line through the third and fourth sightings from the gap, continued to the edge (two
    // steps) and to the one inside it (one step): both edge sightings may have seen the cover.
    const std::ptrdiff_t near_reference = edge + 2 * inward;
    const std::ptrdiff_t far_reference = edge + 3 * inward;
    if (!seen(edge + inward) || !seen(near_reference) || !seen(far_reference)) continue;  // too short a run to judge
    const Eigen::Vector3d step = position(near_reference) - position(far_reference);
    for (std::ptrdiff_t steps = 2; steps >= 1; --steps) {
      const std::ptrdiff_t frame = near_reference - steps * inward;
      if ((position(frame) - (position(near_reference) + static_cast<double>(steps) * step)).norm() <= limit) break;
      track[static_cast<std::size_t>(frame)].reset();
      ++dropped;
    }
  }
  return dropped;
}

std::vector<OcclusionBridge> bridge_hand_occlusions(std::vector<infotheory::NamedTrack>& objects,
                                                    const std::vector<infotheory::NamedTrack>& hands, double reach_m,
                                                    double still_m, int minimum_gap_frames, double frame_rate_hz) {
  std::vector<OcclusionBridge> bridges;
  // The hand's marker may drop out too, for a moment, as it turns over the object: the hand's
  // own short gaps are interpolated for carrying (never for the hand's own measures).
  std::vector<infotheory::NamedTrack> carriers;
  for (const auto& hand : hands) carriers.push_back({hand.name, infotheory::fill_gaps(hand.track, kHandGapFrames)});
  for (auto& object : objects) {
    auto& track = object.track;
    for (const Gap& gap : inner_gaps(track, minimum_gap_frames)) {
      const Pose vanished = anchor_pose(track, gap, true);
      const Pose reappeared = anchor_pose(track, gap, false);
      const bool same_place = (reappeared.position - vanished.position).norm() <= still_m;
      // Of the hands known all through the gap, the one that carried it, nearest over both ends.
      std::optional<Carry> carry;
      for (const auto& hand : carriers) {
        if (!known_throughout(hand.track, gap)) continue;
        if (same_place && !taken_and_returned(hand, carriers, objects, object.name, gap, vanished.position, reach_m,
                                              minimum_gap_frames))
          continue;
        const auto candidate = carry_by(hand, gap, vanished, reappeared, reach_m);
        if (candidate && (!carry || candidate->nearness < carry->nearness)) carry = candidate;
      }
      if (same_place && !carry) {
        // Covered where it lay (a hand reaching over it): it stayed put.
        for (std::size_t frame = gap.before + 1; frame < gap.after; ++frame) {
          track[frame] = infotheory::interpolate_pose(vanished, gap.before, reappeared, gap.after, frame);
        }
        bridges.push_back({object.name, "", gap.before + 1, gap.after - 1});
        continue;
      }
      if (!carry) continue;
      // Still until the hand is nearest, carried at a grip that changes smoothly (T_hand^-1 *
      // T_object at pick-up and at put-down), still again from the put-down on.
      const auto& holder = *carry->hand;
      const auto grip = [&](std::size_t frame, const Pose& object_pose) {
        return holder.track[frame]->to_isometry().inverse() * object_pose.to_isometry();
      };
      const Eigen::Isometry3d grip_at_pick = grip(carry->pick, vanished);
      const Eigen::Isometry3d grip_at_place = grip(carry->place, reappeared);
      const Eigen::Quaterniond turn_at_pick(grip_at_pick.linear());
      const Eigen::Quaterniond turn_at_place(grip_at_place.linear());
      for (std::size_t frame = gap.before + 1; frame < gap.after; ++frame) {
        if (frame <= carry->pick) {
          track[frame] = vanished;
        } else if (frame >= carry->place) {
          track[frame] = reappeared;
        } else {
          const double t = static_cast<double>(frame - carry->pick) / static_cast<double>(carry->place - carry->pick);
          Eigen::Isometry3d held = Eigen::Isometry3d::Identity();
          held.linear() = turn_at_pick.slerp(t, turn_at_place).toRotationMatrix();
          held.translation() = (1.0 - t) * grip_at_pick.translation() + t * grip_at_place.translation();
          track[frame] = Pose::from_isometry(holder.track[frame]->to_isometry() * held);
        }
      }
      bridges.push_back({object.name, holder.name, gap.before + 1, gap.after - 1});
    }
    if (auto bridge = bridge_carried_out_of_sight(object, carriers, objects, reach_m, still_m, minimum_gap_frames,
                                                  frame_rate_hz)) {
      bridges.push_back(std::move(*bridge));
    }
  }
  return bridges;
}

}  // namespace showme::analysis
