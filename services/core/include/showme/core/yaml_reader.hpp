// The one strict reader of showme's YAML files (scene, workcell, marker map, calibration, ChArUco
// board, benchmark, analysis parameters). A typo must not pass for an absent optional key, so
// every map is checked against the keys its format knows, and every problem is one
// InvalidInputError "<source>:<line>: <problem>" (docs/formats.md, "Strict files").
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace showme {

// The fewest single-character insertions, deletions, substitutions and swaps of two neighbours
// that turn `a` into `b` (optimal string alignment distance).
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

// The known name closest to `name` by edit distance, when it is close enough to be the intended
// one (a distance of at most a third of the longer name, at least 1, or `name` a prefix of it
// before '_', as 'yaw' of 'yaw_deg'); nullopt otherwise.
[[nodiscard]] std::optional<std::string> nearest_name(std::string_view name, const std::vector<std::string>& known);

// Where the named entries of a file stand, for the checks that come after reading it
// (input_check.hpp): "<source>:<line>" by entry name (an element's, an object's).
struct SourceLines {
  std::string source;
  std::map<std::string, int> lines;

  // "<source>:<line>" of `name`'s first entry, or "<source>" when it has none.
  [[nodiscard]] std::string at(const std::string& name) const;
  // Records `name` at `node`'s line unless it is recorded already.
  void note(const std::string& name, const YAML::Node& node);
};

// Reads the nodes of one YAML document. Every method throws InvalidInputError naming the source
// and the line of the node at fault; `what` names the value in the message ("size of object
// 'cup_1'"). Not thread safe to share while parsing; holds no node itself.
class YamlReader {
 public:
  // `source` is what messages call the document: its path, or "inline".
  explicit YamlReader(std::string source);

  [[nodiscard]] const std::string& source() const { return source_; }

  // The document of `text`; a syntax error is "<source>:<line>: <parser message>".
  [[nodiscard]] YAML::Node load(const std::string& text) const;

  [[noreturn]] void fail(const YAML::Node& node, std::string_view problem) const;
  [[noreturn]] void fail_at_line(int line, std::string_view problem) const;

  // Throws for a key of `map` that is not among `known` ("unknown key 'yaw' (did you mean
  // 'yaw_deg'?)", or the known keys when none is close), for a key given twice and for a key
  // that is not a plain name. Does nothing when `map` is not a map.
  void expect_keys(const YAML::Node& map, std::initializer_list<std::string_view> known) const;
  void expect_keys(const YAML::Node& map, const std::vector<std::string>& known) const;

  // map[key]; throws "missing required key '<key>' in <what>" at the map's line.
  [[nodiscard]] YAML::Node require(const YAML::Node& map, std::string_view key, std::string_view what) const;
  // `map` itself, after checking it is a map ("<what> must be a mapping (<shape>)").
  const YAML::Node& map(const YAML::Node& node, std::string_view what, std::string_view shape) const;

  // A finite number; "<what> is not a number: 'x'" or "<what> is not a finite number".
  [[nodiscard]] double number(const YAML::Node& node, std::string_view what) const;
  // A whole number that fits an int (or a std::uint64_t); "<what> is not a whole number: 'x'".
  [[nodiscard]] int integer(const YAML::Node& node, std::string_view what) const;
  [[nodiscard]] std::uint64_t unsigned_integer(const YAML::Node& node, std::string_view what) const;
  [[nodiscard]] bool boolean(const YAML::Node& node, std::string_view what) const;
  // A non-empty scalar; "<what> must be a non-empty name".
  [[nodiscard]] std::string text(const YAML::Node& node, std::string_view what) const;
  // A list of min_count to max_count finite numbers.
  [[nodiscard]] std::vector<double> numbers(const YAML::Node& node, std::size_t min_count, std::size_t max_count,
                                            std::string_view what) const;

 private:
  std::string source_;
};

}  // namespace showme
