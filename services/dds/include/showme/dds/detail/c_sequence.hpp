// Filling and reading idlc's C strings and sequences, so that conversions never touch
// dds_sequence_* buffers or free C strings by hand.
#pragma once

#include <dds/dds.h>

#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "showme_control.h"  // dds_sequence_string, dds_sequence_double

namespace showme::dds::detail {

[[nodiscard]] inline char* copy_string(const std::string& value) { return dds_string_dup(value.c_str()); }
[[nodiscard]] inline std::string read_string(const char* value) {
  return value != nullptr ? std::string(value) : std::string();
}

template <class Sequence, class Element, class Convert>
void fill_sequence(Sequence& sequence, const std::vector<Element>& values, Convert convert) {
  using Buffer = std::remove_pointer_t<decltype(sequence._buffer)>;
  const auto length = static_cast<std::uint32_t>(values.size());
  sequence._maximum = length;
  sequence._length = length;
  sequence._release = true;
  sequence._buffer = nullptr;
  if (length == 0) return;
  sequence._buffer = static_cast<Buffer*>(dds_alloc(sizeof(Buffer) * length));
  std::memset(static_cast<void*>(sequence._buffer), 0, sizeof(Buffer) * length);
  for (std::uint32_t i = 0; i < length; ++i) convert(values[i], sequence._buffer[i]);
}

template <class Element, class Sequence, class Convert>
[[nodiscard]] std::vector<Element> read_sequence(const Sequence& sequence, Convert convert) {
  std::vector<Element> values(sequence._length);
  for (std::uint32_t i = 0; i < sequence._length; ++i) convert(sequence._buffer[i], values[i]);
  return values;
}

inline void fill_strings(dds_sequence_string& sequence, const std::vector<std::string>& values) {
  fill_sequence(sequence, values, [](const std::string& value, char*& out) { out = copy_string(value); });
}

[[nodiscard]] inline std::vector<std::string> read_strings(const dds_sequence_string& sequence) {
  return read_sequence<std::string>(sequence, [](const char* value, std::string& out) { out = read_string(value); });
}

inline void fill_doubles(dds_sequence_double& sequence, const std::vector<double>& values) {
  fill_sequence(sequence, values, [](double value, double& out) { out = value; });
}

[[nodiscard]] inline std::vector<double> read_doubles(const dds_sequence_double& sequence) {
  return std::vector<double>(sequence._buffer, sequence._buffer + sequence._length);
}

}  // namespace showme::dds::detail
