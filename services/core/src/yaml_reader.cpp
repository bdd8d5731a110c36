#include "showme/core/yaml_reader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "showme/core/error.hpp"

namespace showme {
namespace {

int line_of(const YAML::Node& node) {
  if (!node.IsDefined()) return 1;
  return std::max(node.Mark().line + 1, 1);
}

std::string shown(const YAML::Node& node) {
  if (node.IsScalar()) return fmt::format("'{}'", node.Scalar());
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment: a swap of two neighbours ('nosie') is one edit, as a typist makes it.
  const std::size_t columns = b.size() + 1;
  std::vector<std::size_t> d((a.size() + 1) * columns);
  const auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * columns + j]; };
  for (std::size_t i = 0; i <= a.size(); ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= b.size(); ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
      }
    }
  }
  return at(a.size(), b.size());
}

std::optional<std::string> nearest_name(std::string_view name, const std::vector<std::string>& known) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& candidate : known) {
    // A key without its unit suffix ('yaw' for 'yaw_deg') is far by edit distance but plainly meant.
    const bool stem = name.size() >= 2 && candidate.size() > name.size() && candidate.starts_with(name) &&
                      candidate[name.size()] == '_';
    const std::size_t distance = stem ? 1 : edit_distance(name, candidate);
    const std::size_t limit = std::max<std::size_t>(1, std::max(name.size(), candidate.size()) / 3);
    if (distance <= limit && (!best || distance < best_distance)) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

std::string SourceLines::at(const std::string& name) const {
  const auto found = lines.find(name);
  return found == lines.end() ? source : fmt::format("{}:{}", source, found->second);
}

void SourceLines::note(const std::string& name, const YAML::Node& node) { lines.emplace(name, line_of(node)); }

YamlReader::YamlReader(std::string source) : source_(std::move(source)) {}

YAML::Node YamlReader::load(const std::string& text) const {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    fail_at_line(std::max(error.mark.line + 1, 1), error.msg);
  }
}

void YamlReader::fail(const YAML::Node& node, std::string_view problem) const { fail_at_line(line_of(node), problem); }

void YamlReader::fail_at_line(int line, std::string_view problem) const {
  throw InvalidInputError(fmt::format("{}:{}: {}", source_, line, problem));
}

void YamlReader::expect_keys(const YAML::Node& map, std::initializer_list<std::string_view> known) const {
  expect_keys(map, std::vector<std::string>(known.begin(), known.end()));
}

void YamlReader::expect_keys(const YAML::Node& map, const std::vector<std::string>& known) const {
  if (!map.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& entry : map) {
    if (!entry.first.IsScalar()) fail(entry.first, "a key must be a plain name");
    const std::string& key = entry.first.Scalar();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      if (const auto nearest = nearest_name(key, known)) {
        fail(entry.first, fmt::format("unknown key '{}' (did you mean '{}'?)", key, *nearest));
      }
      fail(entry.first, fmt::format("unknown key '{}' (known keys: {})", key, fmt::join(known, ", ")));
    }
    if (!seen.insert(key).second) fail(entry.first, fmt::format("key '{}' is given twice", key));
  }
}

YAML::Node YamlReader::require(const YAML::Node& map, std::string_view key, std::string_view what) const {
  const std::string name(key);
  if (!map.IsMap() || !map[name]) fail(map, fmt::format("missing required key '{}' in {}", key, what));
  return map[name];
}

const YAML::Node& YamlReader::map(const YAML::Node& node, std::string_view what, std::string_view shape) const {
  if (!node.IsMap()) fail(node, fmt::format("{} must be a mapping ({})", what, shape));
  return node;
}

double YamlReader::number(const YAML::Node& node, std::string_view what) const {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    fail(node, fmt::format("{} is not a number: {}", what, shown(node)));
  }
  if (!std::isfinite(value)) fail(node, fmt::format("{} is not a finite number: {}", what, shown(node)));
  return value;
}

int YamlReader::integer(const YAML::Node& node, std::string_view what) const {
  int value = 0;
  if (!node.IsScalar() || !YAML::convert<int>::decode(node, value)) {
    fail(node, fmt::format("{} is not a whole number: {}", what, shown(node)));
  }
  return value;
}

std::uint64_t YamlReader::unsigned_integer(const YAML::Node& node, std::string_view what) const {
  std::uint64_t value = 0;
  if (!node.IsScalar() || node.Scalar().starts_with('-') || !YAML::convert<std::uint64_t>::decode(node, value)) {
    fail(node, fmt::format("{} is not a whole number, 0 or more: {}", what, shown(node)));
  }
  return value;
}

bool YamlReader::boolean(const YAML::Node& node, std::string_view what) const {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    fail(node, fmt::format("{} is not true or false: {}", what, shown(node)));
  }
  return value;
}

std::string YamlReader::text(const YAML::Node& node, std::string_view what) const {
  if (!node.IsScalar() || node.Scalar().empty()) fail(node, fmt::format("{} must be a non-empty name", what));
  return node.Scalar();
}

std::vector<double> YamlReader::numbers(const YAML::Node& node, std::size_t min_count, std::size_t max_count,
                                        std::string_view what) const {
  if (!node.IsSequence() || node.size() < min_count || node.size() > max_count) {
    fail(node, min_count == max_count
                   ? fmt::format("{} must be a list of {} numbers", what, min_count)
                   : fmt::format("{} must be a list of {} to {} numbers", what, min_count, max_count));
  }
  std::vector<double> values;
  for (const auto& entry : node) values.push_back(number(entry, what));
  return values;
}

}  // namespace showme
