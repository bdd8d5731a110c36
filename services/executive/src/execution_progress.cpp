#include "showme/executive/execution_progress.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "showme/core/error.hpp"
#include "showme/core/pose_json.hpp"
#include "showme/core/text_file.hpp"

namespace showme::executive {
namespace {

using Json = nlohmann::ordered_json;

constexpr int kFormatVersion = 1;

std::string text(const Json& json, const char* key) {
  if (!json.contains(key) || !json.at(key).is_string())
    throw InvalidInputError(fmt::format("'{}' must be a string", key));
  return json.at(key).get<std::string>();
}

std::uint32_t node_id(const Json& json, const char* what) {
  if (!json.is_number_unsigned() || json.get<std::uint64_t>() > UINT32_MAX) {
    throw InvalidInputError(fmt::format("{} must be node ids", what));
  }
  return json.get<std::uint32_t>();
}

ExecutionProgress parse_progress(const Json& json) {
  if (!json.is_object() || json.value("version", 0) != kFormatVersion) {
    throw InvalidInputError(fmt::format("not an execution progress of version {}", kFormatVersion));
  }
  ExecutionProgress progress;
  progress.demonstration = text(json, "demonstration");
  progress.plan_digest = text(json, "plan_digest");
  if (!json.contains("done") || !json.at("done").is_array()) throw InvalidInputError("'done' must be an array");
  for (const auto& id : json.at("done")) progress.done.push_back(node_id(id, "'done'"));
  if (json.contains("fingers_done") && !json.at("fingers_done").is_null()) {
    progress.fingers_done = node_id(json.at("fingers_done"), "'fingers_done'");
  }
  if (json.contains("held") && !json.at("held").is_null()) {
    progress.held = text(json.at("held"), "name");
    progress.held_in_tip = read_pose_json(json.at("held").at("in_tip"), "held.in_tip");
  }
  if (json.contains("initial_object_poses") && json.at("initial_object_poses").is_array()) {
    for (const auto& element : json.at("initial_object_poses")) {
      progress.initial_object_poses.push_back({text(element, "name"), read_pose_json(element, "initial_object_poses")});
    }
  }
  return progress;
}

}  // namespace

std::string plan_digest(const TaskPlan& plan) {
  std::uint64_t hash = 14695981039346656037ULL;
  const auto add = [&](const std::string& bytes) {
    for (const unsigned char byte : bytes) {
      hash ^= byte;
      hash *= 1099511628211ULL;
    }
  };
  add(plan.demonstration);
  add(std::string(1, '\0'));
  add(plan.behavior_tree_xml);
  return fmt::format("{:016x}", hash);
}

std::optional<ExecutionProgress> read_execution_progress(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return std::nullopt;
  const std::string contents = read_text_file(path, "execution progress");
  try {
    return parse_progress(Json::parse(contents));
  } catch (const Json::exception& json_error) {
    throw InvalidInputError(fmt::format("{}: not an execution progress: {}", path.string(), json_error.what()));
  } catch (const InvalidInputError& invalid) {
    throw InvalidInputError(fmt::format("{}: {}", path.string(), invalid.what()));
  }
}

void write_execution_progress(const std::filesystem::path& path, const ExecutionProgress& progress) {
  Json json;
  json["version"] = kFormatVersion;
  json["demonstration"] = progress.demonstration;
  json["plan_digest"] = progress.plan_digest;
  json["done"] = progress.done;
  json["fingers_done"] = progress.fingers_done ? Json(*progress.fingers_done) : Json(nullptr);
  json["held"] =
      progress.held ? Json{{"name", *progress.held}, {"in_tip", pose_json(progress.held_in_tip)}} : Json(nullptr);
  json["initial_object_poses"] = Json::array();
  for (const ElementPose& element : progress.initial_object_poses) {
    Json entry{{"name", element.name}};
    entry.update(pose_json(element.pose));
    json["initial_object_poses"].push_back(std::move(entry));
  }
  write_text_file(path, json.dump(1) + "\n", "execution progress");
}

std::filesystem::path progress_file_in(const std::filesystem::path& state_dir, const std::string& demonstration) {
  std::filesystem::create_directories(state_dir);
  return state_dir / (file_name_of(demonstration) + ".progress.json");
}

}  // namespace showme::executive
