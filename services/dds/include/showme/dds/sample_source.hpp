// A reader's samples and writer losses as core's transport-free Sourced and SourceLiveliness
// (sample_source.hpp of showme_core): what the DDS adapters of the services hand to their logic.
#pragma once

#include <utility>
#include <vector>

#include "showme/core/sample_source.hpp"
#include "showme/dds/reader.hpp"

namespace showme::dds {

// Reader::take_with_writers(), each writer's publication handle as the source.
template <class T>
[[nodiscard]] std::vector<Sourced<T>> take_sourced(Reader<T>& reader) {
  std::vector<Sourced<T>> samples;
  for (auto& [value, writer] : reader.take_with_writers()) samples.push_back({std::move(value), writer});
  return samples;
}

// Reader::take_liveliness_change() as the sources lost.
template <class T>
[[nodiscard]] SourceLiveliness take_source_liveliness(Reader<T>& reader) {
  auto change = reader.take_liveliness_change();
  return {std::move(change.lost), change.alive_writers};
}

}  // namespace showme::dds
