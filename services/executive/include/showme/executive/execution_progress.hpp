// What an executive has done of a plan, kept in a file (showme-executive --state-dir) so that an
// executive killed mid-task and started again carries on at the action it was running, with what
// it held, instead of starting the task over on a world that has moved on.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "showme/core/element_poses.hpp"
#include "showme/core/pose.hpp"
#include "showme/core/task_plan.hpp"

namespace showme::executive {

struct ExecutionProgress {
  std::string demonstration;
  std::string plan_digest;                    // of the plan's Behavior Tree: another plan starts afresh
  std::vector<std::uint32_t> done;            // action nodes (node ids) that succeeded
  std::optional<std::uint32_t> fingers_done;  // the running action whose finger motion ended
  std::optional<std::string> held;            // the object in the hand, and its pose in the tip frame
  Pose held_in_tip;
  std::vector<ElementPose> initial_object_poses;  // the first observation, before anything moved
};

// A digest (FNV-1a, 64 bits, hexadecimal) of the plan's demonstration and Behavior Tree XML.
[[nodiscard]] std::string plan_digest(const TaskPlan& plan);

// Nothing when the file does not exist; InvalidInputError "<path>: ..." for one that does not parse.
[[nodiscard]] std::optional<ExecutionProgress> read_execution_progress(const std::filesystem::path& path);
// Written beside the file and renamed into place.
void write_execution_progress(const std::filesystem::path& path, const ExecutionProgress& progress);

// The progress file of `demonstration`'s plan in a state directory, which it creates if missing.
[[nodiscard]] std::filesystem::path progress_file_in(const std::filesystem::path& state_dir,
                                                     const std::string& demonstration);

}  // namespace showme::executive
