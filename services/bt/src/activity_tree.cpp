#include "showme/bt/activity_tree.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "showme/core/error.hpp"

namespace showme::bt {
namespace {

constexpr std::string_view kSequence = "Sequence";
constexpr std::string_view kActivityPrefix = "activity_";
constexpr std::string_view kNameSeparator = ", ";
// Characters that would make the activity name ambiguous to parse back.
constexpr std::string_view kReservedCharacters = "(),";

void check_element_name(std::string_view role, const std::string& name) {
  if (name.empty()) {
    throw InvalidInputError(fmt::format("activity {} name is empty", role));
  }
  const auto reserved = [](char c) {
    return kReservedCharacters.find(c) != std::string_view::npos || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  };
  if (std::any_of(name.begin(), name.end(), reserved)) {
    throw InvalidInputError(
        fmt::format("activity {} name \"{}\" contains '(', ')', ',' or a control character, which the "
                    "activity Sequence's name cannot carry",
                    role, name));
  }
}

// Hand and object from "activity_<n>(<hand>, <object>)"; false when the name is not of that form.
bool parse_activity_name(std::string_view name, ActivityPlan& activity) {
  if (!name.starts_with(kActivityPrefix) || !name.ends_with(')')) {
    return false;
  }
  name.remove_prefix(kActivityPrefix.size());
  name.remove_suffix(1);
  const auto open = name.find('(');
  if (open == 0 || open == std::string_view::npos ||
      !std::all_of(name.begin(), name.begin() + static_cast<std::ptrdiff_t>(open),
                   [](char c) { return c >= '0' && c <= '9'; })) {
    return false;
  }
  const auto inside = name.substr(open + 1);
  const auto separator = inside.find(kNameSeparator);
  if (separator == std::string_view::npos) {
    return false;
  }
  activity.hand = std::string(inside.substr(0, separator));
  activity.object = std::string(inside.substr(separator + kNameSeparator.size()));
  try {
    check_element_name("hand", activity.hand);
    check_element_name("object", activity.object);
  } catch (const InvalidInputError&) {
    return false;
  }
  return true;
}

}  // namespace

std::string activity_sequence_name(std::size_t number, const ActivityPlan& activity) {
  check_element_name("hand", activity.hand);
  check_element_name("object", activity.object);
  return fmt::format("{}{}({}{}{})", kActivityPrefix, number, activity.hand, kNameSeparator, activity.object);
}

BehaviorTree build_behavior_tree(const std::vector<ActivityPlan>& activities, std::string tree_id,
                                 const NodeRegistry& registry) {
  if (tree_id.empty()) {
    throw InvalidInputError("a Behavior Tree needs a non-empty ID");
  }
  if (activities.empty()) {
    throw InvalidInputError("no activities: a Behavior Tree needs at least one (BT.CPP rejects an empty Sequence)");
  }
  BehaviorTree tree;
  tree.id = std::move(tree_id);
  tree.root.kind = kSequence;
  tree.root.name = tree.id;
  for (std::size_t a = 0; a < activities.size(); ++a) {
    const auto& activity = activities[a];
    TreeNode sequence;
    sequence.kind = kSequence;
    try {
      sequence.name = activity_sequence_name(a + 1, activity);
      if (activity.primitives.empty()) {
        throw InvalidInputError("no primitives (BT.CPP rejects an empty Sequence)");
      }
      for (std::size_t p = 0; p < activity.primitives.size(); ++p) {
        const auto& primitive = activity.primitives[p];
        try {
          sequence.children.push_back(registry.model_for(primitive.type).build(primitive));
        } catch (const InvalidInputError& error) {
          throw InvalidInputError(fmt::format("primitive {}: {}", p + 1, error.what()));
        }
      }
    } catch (const InvalidInputError& error) {
      throw InvalidInputError(fmt::format("activity {}: {}", a + 1, error.what()));
    }
    tree.root.children.push_back(std::move(sequence));
  }
  return tree;
}

std::vector<ActivityPlan> activities_of(const BehaviorTree& tree, const NodeRegistry& registry) {
  const auto fail = [&](const std::string& problem) {
    return InvalidInputError(fmt::format("Behavior Tree '{}': {}", tree.id, problem));
  };
  if (tree.root.kind != kSequence || !tree.root.ports.empty()) {
    throw fail(fmt::format("the root is a {} with {} ports, not the Sequence of activities", tree.root.kind,
                           tree.root.ports.size()));
  }
  std::vector<ActivityPlan> activities;
  for (std::size_t a = 0; a < tree.root.children.size(); ++a) {
    const auto& sequence = tree.root.children[a];
    ActivityPlan activity;
    if (sequence.kind != kSequence || !sequence.ports.empty() || !parse_activity_name(sequence.name, activity)) {
      throw fail(
          fmt::format("child {} of the root ({} \"{}\") is not an activity Sequence named "
                      "\"activity_<n>(<hand>, <object>)\"",
                      a + 1, sequence.kind, sequence.name));
    }
    for (std::size_t p = 0; p < sequence.children.size(); ++p) {
      const auto& action = sequence.children[p];
      const auto* model = registry.find(action.kind);
      if (model == nullptr) {
        throw fail(fmt::format("activity {}, node {}: {} is not a showme action node", a + 1, p + 1, action.kind));
      }
      try {
        activity.primitives.push_back(model->read(action));
      } catch (const InvalidInputError& error) {
        throw fail(fmt::format("activity {}, node {}: {}", a + 1, p + 1, error.what()));
      }
    }
    activities.push_back(std::move(activity));
  }
  return activities;
}

}  // namespace showme::bt
