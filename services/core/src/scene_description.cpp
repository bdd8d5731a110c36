#include "showme/core/scene_description.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <set>

#include "showme/core/error.hpp"
#include "showme/core/text_file.hpp"
#include "showme/core/yaml_reader.hpp"

namespace showme {
namespace {

class SceneParser {
 public:
  explicit SceneParser(const YamlReader& reader) : reader_(reader) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& problem) const { reader_.fail(node, problem); }

  std::string name(const YAML::Node& node, const char* what) {
    if (!node.IsScalar() || node.Scalar().empty()) fail(node, fmt::format("{} name must be a non-empty string", what));
    std::string value = node.Scalar();
    if (!names_.insert(value).second) fail(node, fmt::format("name '{}' is used twice", value));
    return value;
  }

  std::array<double, 3> size(const YAML::Node& node, const std::string& object) const {
    if (!node.IsSequence() || node.size() != 3)
      fail(node, fmt::format("object '{}': size must be [dx, dy, dz]", object));
    std::array<double, 3> size{};
    for (std::size_t i = 0; i < 3; ++i) {
      size[i] = reader_.number(node[i], fmt::format("object '{}': size entry", object));
      if (size[i] <= 0.0) fail(node[i], fmt::format("object '{}': size entries must be positive metres", object));
    }
    return size;
  }

 private:
  const YamlReader& reader_;
  std::set<std::string> names_;
};

}  // namespace

std::vector<std::string> SceneDescription::object_names() const {
  std::vector<std::string> names;
  for (const auto& object : objects) names.push_back(object.name);
  return names;
}

bool SceneDescription::is_hand(const std::string& name) const {
  return std::find(hands.begin(), hands.end(), name) != hands.end();
}

bool SceneDescription::is_object(const std::string& name) const {
  return std::any_of(objects.begin(), objects.end(), [&](const auto& object) { return object.name == name; });
}

SceneDescription parse_scene_description(const std::string& yaml_text, const std::string& source_name,
                                         SourceLines* lines) {
  const YamlReader reader(source_name);
  const YAML::Node root = reader.load(yaml_text);
  SceneParser parser(reader);
  if (!root.IsMap()) reader.fail_at_line(1, "the scene file must be a mapping with 'hands' and 'objects'");
  reader.expect_keys(root, {"hands", "objects"});
  SceneDescription scene;
  const YAML::Node hands = root["hands"];
  if (!hands || !hands.IsSequence() || hands.size() == 0) {
    throw InvalidInputError(fmt::format("{}:{}: the scene lists no hands ('hands: [name, ...]')", source_name,
                                        hands ? hands.Mark().line + 1 : 1));
  }
  for (const auto& hand : hands) {
    scene.hands.push_back(parser.name(hand, "hand"));
    if (lines != nullptr) lines->note(scene.hands.back(), hand);
  }
  const YAML::Node objects = root["objects"];
  if (objects && !objects.IsSequence()) parser.fail(objects, "'objects' must be a list");
  if (objects) {
    for (const auto& entry : objects) {
      ObjectDescription object;
      if (entry.IsScalar()) {
        object.name = parser.name(entry, "object");
      } else if (entry.IsMap()) {
        reader.expect_keys(entry, {"name", "size"});
        object.name = parser.name(reader.require(entry, "name", "an object entry"), "object");
        if (entry["size"]) object.size = parser.size(entry["size"], object.name);
      } else {
        parser.fail(entry, "an object must be a name or {name: ..., size: [dx, dy, dz]}");
      }
      if (lines != nullptr) lines->note(object.name, entry);
      scene.objects.push_back(std::move(object));
    }
  }
  return scene;
}

SceneDescription read_scene_description(const std::filesystem::path& path, SourceLines* lines) {
  if (lines != nullptr) lines->source = path.string();
  return parse_scene_description(read_text_file(path, "scene file"), path.string(), lines);
}

}  // namespace showme
