// The one strict YAML reader: unknown keys with the nearest known one, missing keys naming their
// map, wrong types and non-finite numbers, all as "<file>:<line>: <problem>".
#include <gtest/gtest.h>

#include "showme/core/error.hpp"
#include "showme/core/yaml_reader.hpp"

namespace showme {
namespace {

template <class Read>
std::string error_of(Read read) {
  try {
    read();
  } catch (const InvalidInputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(NearestName, SuggestsOnlyCloseNames) {
  const std::vector<std::string> known{"position", "yaw_deg", "orientation", "size"};
  EXPECT_EQ(nearest_name("postion", known), "position");
  EXPECT_EQ(nearest_name("sise", known), "size");
  EXPECT_EQ(nearest_name("yaw", known), "yaw_deg") << "a key without its unit suffix";
  EXPECT_EQ(nearest_name("orientaton", known), "orientation");
  EXPECT_EQ(nearest_name("postiion", known), "position") << "a swap is one edit";
  EXPECT_EQ(nearest_name("colour", known), std::nullopt);
  EXPECT_EQ(nearest_name("x", known), std::nullopt);
  EXPECT_EQ(nearest_name("sizes", std::vector<std::string>{"size", "sizes_x"}), "size") << "the nearest wins";
}

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("", ""), 0U);
  EXPECT_EQ(edit_distance("size", "size"), 0U);
  EXPECT_EQ(edit_distance("sise", "size"), 1U);
  EXPECT_EQ(edit_distance("object", "objects"), 1U);
  EXPECT_EQ(edit_distance("nosie", "noise"), 1U);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3U);
  EXPECT_EQ(edit_distance("cup_one", "cup_1"), 3U);
  EXPECT_EQ(edit_distance("", "abc"), 3U);
}

TEST(YamlReader, RefusesUnknownAndRepeatedKeysAtTheirLine) {
  const YamlReader reader("f.yaml");
  const YAML::Node root = reader.load("a: 1\nyaw: 2\n");
  EXPECT_EQ(error_of([&] {
              reader.expect_keys(root, {"a", "yaw_deg"});
            }),
            "f.yaml:2: unknown key 'yaw' (did you mean 'yaw_deg'?)");
  EXPECT_EQ(error_of([&] { reader.expect_keys(root, {"a", "b"}); }), "f.yaml:2: unknown key 'yaw' (known keys: a, b)");
  EXPECT_EQ(error_of([&] { reader.expect_keys(root, {"a", "yaw"}); }), "no error");
  EXPECT_EQ(error_of([&] { reader.expect_keys(reader.load("a: 1\n\na: 2\n"), {"a"}); }),
            "f.yaml:3: key 'a' is given twice");
  EXPECT_EQ(error_of([&] { reader.expect_keys(reader.load("[1, 2]: 1\n"), {"a"}); }),
            "f.yaml:1: a key must be a plain name");
}

TEST(YamlReader, NamesTheMapThatLacksARequiredKey) {
  const YamlReader reader("f.yaml");
  const YAML::Node root = reader.load("# comment\ntable:\n  position: [0, 0]\n");
  EXPECT_EQ(error_of([&] { (void)reader.require(root["table"], "size", "the table"); }),
            "f.yaml:3: missing required key 'size' in the table");
  EXPECT_EQ(reader.require(root["table"], "position", "the table").size(), 2U);
}

TEST(YamlReader, RefusesWrongTypesAndNonFiniteNumbers) {
  const YamlReader reader("f.yaml");
  const YAML::Node root = reader.load("n: abc\ninf: .inf\nnan: .nan\nl: [1, 2]\ni: 1.5\nu: -1\nb: maybe\ne: ''\n");
  EXPECT_EQ(error_of([&] { (void)reader.number(root["n"], "'n'"); }), "f.yaml:1: 'n' is not a number: 'abc'");
  EXPECT_EQ(error_of([&] { (void)reader.number(root["inf"], "'inf'"); }),
            "f.yaml:2: 'inf' is not a finite number: '.inf'");
  EXPECT_EQ(error_of([&] { (void)reader.number(root["nan"], "'nan'"); }),
            "f.yaml:3: 'nan' is not a finite number: '.nan'");
  EXPECT_EQ(error_of([&] { (void)reader.number(root["l"], "'l'"); }), "f.yaml:4: 'l' is not a number: a list");
  EXPECT_EQ(error_of([&] { (void)reader.integer(root["i"], "'i'"); }), "f.yaml:5: 'i' is not a whole number: '1.5'");
  EXPECT_EQ(error_of([&] { (void)reader.unsigned_integer(root["u"], "'u'"); }),
            "f.yaml:6: 'u' is not a whole number, 0 or more: '-1'");
  EXPECT_EQ(error_of([&] { (void)reader.boolean(root["b"], "'b'"); }), "f.yaml:7: 'b' is not true or false: 'maybe'");
  EXPECT_EQ(error_of([&] { (void)reader.text(root["e"], "'e'"); }), "f.yaml:8: 'e' must be a non-empty name");
  EXPECT_EQ(error_of([&] { (void)reader.numbers(root["l"], 3, 3, "'l'"); }),
            "f.yaml:4: 'l' must be a list of 3 numbers");
  EXPECT_EQ(reader.numbers(root["l"], 2, 3, "'l'"), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(reader.integer(reader.load("7"), "seven"), 7);
}

TEST(YamlReader, SyntaxErrorsNameTheLine) {
  const YamlReader reader("f.yaml");
  const std::string message = error_of([&] { (void)reader.load("a: 1\nb: [\n"); });
  EXPECT_EQ(message.rfind("f.yaml:", 0), 0U) << message;
}

}  // namespace
}  // namespace showme
