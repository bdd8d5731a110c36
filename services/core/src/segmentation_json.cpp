#include "showme/core/segmentation_json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <string_view>

#include "showme/core/error.hpp"
#include "showme/core/text_file.hpp"

namespace showme {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::array<std::pair<PrimitiveType, std::string_view>, 5> kPrimitiveNames{{
    {PrimitiveType::kMoveTo, "move_to"},
    {PrimitiveType::kGrasp, "grasp"},
    {PrimitiveType::kRelease, "release"},
    {PrimitiveType::kMovePattern, "move_pattern"},
    {PrimitiveType::kMoveAway, "move_away"},
}};

std::string_view name_of(PrimitiveType type) {
  for (const auto& [value, name] : kPrimitiveNames) {
    if (value == type) return name;
  }
  return "?";
}

Json oo_json(OoType type) {
  switch (type) {
    case OoType::kNone:
      return nullptr;
    case OoType::kSignificant:
      return "significant";
    case OoType::kTemporary:
      return "temporary";
  }
  return nullptr;
}

// Reading: every problem names the file and the place in it.
class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    throw InvalidInputError(fmt::format("{}: {}: {}", source_, where, problem));
  }

  const Json& field(const Json& json, const char* key, const std::string& where) const {
    if (!json.is_object() || !json.contains(key)) fail(where, fmt::format("missing '{}'", key));
    return json.at(key);
  }

  std::string text(const Json& json, const char* key, const std::string& where) const {
    const auto& value = field(json, key, where);
    if (!value.is_string()) fail(where, fmt::format("'{}' must be a string", key));
    return value.get<std::string>();
  }

  std::string optional_text(const Json& json, const char* key, const std::string& where) const {
    if (!json.contains(key) || json.at(key).is_null()) return {};
    return text(json, key, where);
  }

  std::uint64_t frame(const Json& json, const char* key, const std::string& where) const {
    const auto& value = field(json, key, where);
    if (!value.is_number_unsigned() && !(value.is_number_integer() && value.get<std::int64_t>() >= 0)) {
      fail(where, fmt::format("'{}' must be a frame number (0 or more)", key));
    }
    return value.get<std::uint64_t>();
  }

  Pose pose(const Json& json, const std::string& where) const {
    try {
      return read_pose_json(json, where);
    } catch (const InvalidInputError& error) {
      throw InvalidInputError(fmt::format("{}: {}", source_, error.what()));
    }
  }

  Primitive primitive(const Json& json, const std::string& where) const {
    Primitive result;
    const auto type = text(json, "type", where);
    const auto found = std::find_if(kPrimitiveNames.begin(), kPrimitiveNames.end(),
                                    [&](const auto& entry) { return entry.second == type; });
    if (found == kPrimitiveNames.end()) fail(where, fmt::format("unknown primitive type '{}'", type));
    result.type = found->first;
    result.object = optional_text(json, "object", where);
    result.target = optional_text(json, "target", where);
    if (json.contains("relative_pose") && !json.at("relative_pose").is_null()) {
      result.relative_pose = pose(json.at("relative_pose"), where + ".relative_pose");
    }
    if (json.contains("pattern") && json.at("pattern").is_array()) {
      for (std::size_t i = 0; i < json.at("pattern").size(); ++i) {
        result.pattern.push_back(pose(json.at("pattern")[i], fmt::format("{}.pattern[{}]", where, i)));
      }
    }
    return result;
  }

  InteractionUnit unit(const Json& json, const std::string& where) const {
    InteractionUnit result;
    result.start_frame = frame(json, "start_frame", where);
    result.end_frame = frame(json, "end_frame", where);
    const auto kind = text(json, "kind", where);
    if (kind == "HO") {
      result.kind = UnitKind::kHO;
    } else if (kind == "HOO") {
      result.kind = UnitKind::kHOO;
    } else {
      fail(where, fmt::format("unit kind '{}' is neither HO nor HOO", kind));
    }
    result.object = optional_text(json, "object", where);
    if (json.contains("unity") && json.at("unity").is_array()) {
      for (const auto& member : json.at("unity")) {
        if (!member.is_string()) fail(where, "unity members must be names");
        result.unity.push_back(member.get<std::string>());
      }
    }
    if (const auto background = optional_text(json, "background", where); !background.empty())
      result.background = background;
    const auto oo = optional_text(json, "oo", where);
    if (oo == "significant") {
      result.oo = OoType::kSignificant;
    } else if (oo == "temporary") {
      result.oo = OoType::kTemporary;
    } else if (!oo.empty()) {
      fail(where, fmt::format("unit oo '{}' is neither significant nor temporary", oo));
    }
    if (json.contains("complexity") && json.at("complexity").is_boolean())
      result.complexity = json.at("complexity").get<bool>();
    return result;
  }

 private:
  const std::string& source_;
};

}  // namespace

nlohmann::ordered_json primitive_json(const Primitive& primitive) {
  Json json{{"type", name_of(primitive.type)}};
  if (!primitive.object.empty()) json["object"] = primitive.object;
  if (!primitive.target.empty()) json["target"] = primitive.target;
  if (primitive.relative_pose) json["relative_pose"] = pose_json(*primitive.relative_pose);
  if (!primitive.pattern.empty()) {
    auto& pattern = json["pattern"] = Json::array();
    for (const auto& pose : primitive.pattern) pattern.push_back(pose_json(pose));
  }
  return json;
}

nlohmann::ordered_json segmentation_json(const Segmentation& segmentation) {
  Json activities = Json::array();
  for (const auto& activity : segmentation.activities) {
    Json units = Json::array();
    for (const auto& unit : activity.units) {
      units.push_back({{"start_frame", unit.start_frame},
                       {"end_frame", unit.end_frame},
                       {"kind", unit.kind == UnitKind::kHOO ? "HOO" : "HO"},
                       {"object", unit.object},
                       {"unity", unit.unity},
                       {"background", unit.background ? Json(*unit.background) : Json(nullptr)},
                       {"oo", oo_json(unit.oo)},
                       {"complexity", unit.complexity}});
    }
    Json primitives = Json::array();
    for (const auto& primitive : activity.primitives) primitives.push_back(primitive_json(primitive));
    activities.push_back({{"start_frame", activity.start_frame},
                          {"end_frame", activity.end_frame},
                          {"hand", activity.hand},
                          {"object", activity.object},
                          {"units", units},
                          {"primitives", primitives}});
  }
  Json json{{"fps", segmentation.fps}, {"frames", segmentation.frames}, {"activities", activities}};
  if (!segmentation.demonstration.empty()) json["demonstration"] = segmentation.demonstration;
  return json;
}

Segmentation parse_segmentation_json(const std::string& text, const std::string& source_name) {
  Json root;
  try {
    root = Json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    throw InvalidInputError(fmt::format("{}: not JSON: {}", source_name, error.what()));
  }
  const Reader reader(source_name);
  if (!root.is_object()) reader.fail("top level", "must be an object with fps, frames and activities");
  Segmentation segmentation;
  const auto& fps = reader.field(root, "fps", "top level");
  if (!fps.is_number() || fps.get<double>() <= 0.0) reader.fail("fps", "must be a positive number");
  segmentation.fps = fps.get<double>();
  segmentation.frames = reader.frame(root, "frames", "top level");
  segmentation.demonstration = reader.optional_text(root, "demonstration", "top level");
  const auto& activities = reader.field(root, "activities", "top level");
  if (!activities.is_array()) reader.fail("activities", "must be a list");
  for (std::size_t a = 0; a < activities.size(); ++a) {
    const auto where = fmt::format("activities[{}]", a);
    const auto& json = activities[a];
    Activity activity;
    activity.start_frame = reader.frame(json, "start_frame", where);
    activity.end_frame = reader.frame(json, "end_frame", where);
    activity.hand = reader.text(json, "hand", where);
    activity.object = reader.text(json, "object", where);
    if (json.contains("units")) {
      const auto& units = json.at("units");
      if (!units.is_array()) reader.fail(where, "'units' must be a list");
      for (std::size_t u = 0; u < units.size(); ++u)
        activity.units.push_back(reader.unit(units[u], fmt::format("{}.units[{}]", where, u)));
    }
    const auto& primitives = reader.field(json, "primitives", where);
    if (!primitives.is_array()) reader.fail(where, "'primitives' must be a list");
    for (std::size_t p = 0; p < primitives.size(); ++p) {
      activity.primitives.push_back(reader.primitive(primitives[p], fmt::format("{}.primitives[{}]", where, p)));
    }
    segmentation.activities.push_back(std::move(activity));
  }
  return segmentation;
}

Segmentation read_segmentation_json(const std::filesystem::path& path) {
  return parse_segmentation_json(read_text_file(path, "segmentation file"), path.string());
}

}  // namespace showme
