// The scene file (YAML, docs/formats.md): which elements of a pose stream are hands and which are
// objects, with an optional box size per object.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace showme {

struct SourceLines;

struct ObjectDescription {
  std::string name;
  std::optional<std::array<double, 3>> size;  // box dx, dy, dz in metres
  friend bool operator==(const ObjectDescription&, const ObjectDescription&) = default;
};

struct SceneDescription {
  std::vector<std::string> hands;
  std::vector<ObjectDescription> objects;

  [[nodiscard]] std::vector<std::string> object_names() const;
  [[nodiscard]] bool is_hand(const std::string& name) const;
  [[nodiscard]] bool is_object(const std::string& name) const;
  friend bool operator==(const SceneDescription&, const SceneDescription&) = default;
};

// Throws InvalidInputError "<source>:<line>: <problem>" for YAML that does not parse, no hands,
// an empty or repeated name, a name used for a hand and an object, or a size that is not three
// positive numbers, and for a key the format does not have (docs/formats.md, "Strict files").
// `lines`, when given, gets the line of every hand and object by name.
[[nodiscard]] SceneDescription parse_scene_description(const std::string& yaml_text, const std::string& source_name,
                                                       SourceLines* lines = nullptr);
[[nodiscard]] SceneDescription read_scene_description(const std::filesystem::path& path, SourceLines* lines = nullptr);

}  // namespace showme
