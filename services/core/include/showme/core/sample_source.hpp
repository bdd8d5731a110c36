// Who sent a sample, for a service that must tell its senders apart (whose command it runs, whose
// stream it resumes) without knowing the transport: an opaque id per writer, and the writers lost.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace showme {

// A writer's id, unique while it lives (the DDS adapters use its publication handle).
using SourceId = std::uint64_t;

// A sample and the writer it came from.
template <class T>
struct Sourced {
  T value;
  SourceId source{0};
};

// The writers whose liveliness lapsed since the last look, and how many are alive now.
struct SourceLiveliness {
  std::vector<SourceId> lost;
  std::uint32_t alive{0};

  // True when `source` is among the lost, or when no writer is alive any more.
  [[nodiscard]] bool lost_source(SourceId source) const {
    return alive == 0 || std::find(lost.begin(), lost.end(), source) != lost.end();
  }
  // True when some writer may have been lost since the last look.
  [[nodiscard]] bool any_lost() const { return !lost.empty() || alive == 0; }
};

}  // namespace showme
