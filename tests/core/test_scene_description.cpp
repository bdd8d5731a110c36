// The scene YAML of docs/formats.md.
#include <gtest/gtest.h>

#include "showme/core/error.hpp"
#include "showme/core/scene_description.hpp"

namespace showme {
namespace {

std::string error_of(const std::string& text) {
  try {
    (void)parse_scene_description(text, "scene.yaml");
  } catch (const InvalidInputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(SceneDescription, ReadsHandsAndObjectsWithOptionalSizes) {
  const auto scene = parse_scene_description(
      "hands: [right]\nobjects:\n  - {name: cup, size: [0.08, 0.08, 0.1]}\n  - {name: tray}\n  - box\n", "scene.yaml");
  EXPECT_EQ(scene.hands, std::vector<std::string>{"right"});
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(scene.objects[0].size, (std::array<double, 3>{0.08, 0.08, 0.1}));
  EXPECT_FALSE(scene.objects[1].size.has_value());
  EXPECT_EQ(scene.object_names(), (std::vector<std::string>{"cup", "tray", "box"}));
  EXPECT_TRUE(scene.is_hand("right"));
  EXPECT_TRUE(scene.is_object("box"));
}

TEST(SceneDescription, BadInputNamesFileLineAndProblem) {
  EXPECT_EQ(error_of("objects: [cup]\n"), "scene.yaml:1: the scene lists no hands ('hands: [name, ...]')");
  EXPECT_EQ(error_of("hands: [h]\nobjects:\n  - {name: h}\n"), "scene.yaml:3: name 'h' is used twice");
  EXPECT_EQ(error_of("hands: [h]\nobjects:\n  - {name: cup, size: [1, 2]}\n"),
            "scene.yaml:3: object 'cup': size must be [dx, dy, dz]");
  EXPECT_EQ(error_of("hands: [h]\nobjects:\n  - {name: cup, size: [1, -2, 3]}\n"),
            "scene.yaml:3: object 'cup': size entries must be positive metres");
  EXPECT_NE(error_of("hands: [h\n").find("scene.yaml:"), std::string::npos);
}

// Found by fuzz_scene_description: an object entry without a 'name' key escaped as
// YAML::InvalidNode instead of being refused.
TEST(SceneDescription, ObjectWithoutNameIsRefused) {
  EXPECT_EQ(error_of("hands:\n  - hand\nobjects:\n  - na=me: \"a b\"\n    size: [1, 2, 3]\n"),
            "scene.yaml:4: unknown key 'na=me' (did you mean 'name'?)");
  EXPECT_EQ(error_of("hands: [h]\nobjects: [{size: [1, 2, 3]}]\n"),
            "scene.yaml:2: missing required key 'name' in an object entry");
}

// A typo must not pass for an absent optional key.
TEST(SceneDescription, UnknownKeysAreRefusedWithTheNearestKnownOne) {
  EXPECT_EQ(error_of("hands: [h]\nobjects:\n  - {name: cup, sise: [0.1, 0.1, 0.1]}\n"),
            "scene.yaml:3: unknown key 'sise' (did you mean 'size'?)");
  EXPECT_EQ(error_of("hands: [h]\nobject:\n  - {name: cup}\n"),
            "scene.yaml:2: unknown key 'object' (did you mean 'objects'?)");
  EXPECT_EQ(error_of("hands: [h]\ncolour: red\n"), "scene.yaml:2: unknown key 'colour' (known keys: hands, objects)");
  EXPECT_EQ(error_of("hands: [h]\nobjects:\n  - {name: cup, size: [0.1, .nan, 0.1]}\n"),
            "scene.yaml:3: object 'cup': size entry is not a finite number: '.nan'");
}

}  // namespace
}  // namespace showme
