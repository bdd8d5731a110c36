#include "showme/core/input_check.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <set>
#include <system_error>

#include "showme/core/scene_object_geometry.hpp"

namespace showme {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> scene_elements(const SceneDescription& scene) {
  std::vector<std::string> elements = scene.hands;
  for (const auto& object : scene.objects) elements.push_back(object.name);
  return elements;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

class Findings {
 public:
  void pass(std::string text) { check_.findings.push_back({false, std::move(text)}); }
  void mismatch(std::string text) { check_.findings.push_back({true, std::move(text)}); }
  [[nodiscard]] InputCheck take() { return std::move(check_); }

 private:
  InputCheck check_;
};

void check_markers(const InputCheckInputs& inputs, Findings& findings) {
  const CheckedMarkers& markers = *inputs.markers;
  const auto elements = scene_elements(inputs.scene);
  std::vector<std::string> unmarked;
  for (const auto& element : elements) {
    if (!contains(markers.elements, element)) unmarked.push_back(element);
  }
  std::vector<std::string> unknown;
  for (const auto& element : markers.elements) {
    if (!contains(elements, element) && !contains(unknown, element)) unknown.push_back(element);
  }
  const std::string& map = markers.lines.source;
  const std::string& scene = inputs.scene_lines.source;
  for (const auto& element : unknown) {
    if (unmarked.empty()) {
      findings.mismatch(
          fmt::format("{}: marker element '{}' is not an element of {}", markers.lines.at(element), element, scene));
      continue;
    }
    const auto nearest = std::min_element(unmarked.begin(), unmarked.end(), [&](const auto& a, const auto& b) {
      return edit_distance(element, a) < edit_distance(element, b);
    });
    findings.mismatch(fmt::format("{}: marker element '{}' is not an element of {}, whose '{}' ({}) has no marker",
                                  markers.lines.at(element), element, scene, *nearest,
                                  inputs.scene_lines.at(*nearest)));
    unmarked.erase(nearest);
  }
  for (const auto& element : unmarked) {
    findings.mismatch(
        fmt::format("{}: scene element '{}' has no marker in {}", inputs.scene_lines.at(element), element, map));
  }
  if (unknown.empty() && unmarked.empty()) {
    findings.pass(fmt::format("{}: {} markers, every one on an element of {}, every element marked", map,
                              markers.elements.size(), scene));
  }
}

void check_workcell(const InputCheckInputs& inputs, Findings& findings) {
  const CheckedWorkcell& checked = *inputs.workcell;
  const Workcell& cell = checked.cell;
  const Pose base_from_table = cell.robot_base.inverse();
  for (const auto& object : cell.objects) {
    const std::string where = checked.lines.at(object.name);
    if (!inputs.scene.is_object(object.name)) {
      findings.mismatch(fmt::format("{}: workcell object '{}' is not an object of {}", where, object.name,
                                    inputs.scene_lines.source));
      continue;
    }
    const Eigen::Vector3d& centre = object.pose.position;
    const double bottom = centre.z() - half_extent(object, Eigen::Vector3d::UnitZ());
    bool on_table = bottom >= -kOnTableTolerance;
    if (cell.table) {
      const Eigen::Vector3d offset = centre - cell.table->pose.position;
      on_table = on_table && std::abs(offset.x()) <= 0.5 * cell.table->dimensions[0] + kOnTableTolerance &&
                 std::abs(offset.y()) <= 0.5 * cell.table->dimensions[1] + kOnTableTolerance;
    }
    if (!on_table) {
      findings.mismatch(fmt::format("{}: workcell object '{}' at ({:.3f}, {:.3f}, {:.3f}) m is not on the table", where,
                                    object.name, centre.x(), centre.y(), centre.z()));
      continue;
    }
    const double distance = (base_from_table * object.pose).position.norm();
    if (distance > inputs.robot_reach_m) {
      findings.mismatch(
          fmt::format("{}: workcell object '{}' is {:.2f} m from the robot's base, beyond {}'s reach of "
                      "{:.2f} m",
                      where, object.name, distance, inputs.robot_name, inputs.robot_reach_m));
    } else {
      findings.pass(fmt::format("{}: '{}' is on the table, {:.2f} m from the robot's base (reach {:.2f} m)", where,
                                object.name, distance, inputs.robot_reach_m));
    }
  }
}

void check_camera(const CheckedCamera& camera, Findings& findings) {
  const auto& c = camera.calibration_size;
  const auto& v = camera.video_size;
  if (c == v) {
    findings.pass(fmt::format("{}: {}x{} pixels, as {}'s frames", camera.calibration, c[0], c[1], camera.video));
  } else {
    findings.mismatch(fmt::format("{}: frames are {}x{} pixels, the calibration {} is for {}x{}", camera.video, v[0],
                                  v[1], camera.calibration, c[0], c[1]));
  }
}

}  // namespace

std::size_t InputCheck::mismatches() const {
  return static_cast<std::size_t>(
      std::count_if(findings.begin(), findings.end(), [](const InputFinding& finding) { return finding.mismatch; }));
}

const InputFinding* InputCheck::first_mismatch() const {
  const auto found =
      std::find_if(findings.begin(), findings.end(), [](const InputFinding& finding) { return finding.mismatch; });
  return found == findings.end() ? nullptr : &*found;
}

std::string InputCheck::summary() const {
  const std::size_t bad = mismatches();
  if (bad == 0) return fmt::format("{} checks: all passed", findings.size());
  return fmt::format("{} checks: {} mismatch{}", findings.size(), bad, bad == 1 ? "" : "es");
}

std::optional<std::string> directory_write_problem(const fs::path& directory) {
  std::error_code error;
  fs::path existing = directory.empty() ? fs::path(".") : directory;
  while (!fs::exists(existing, error)) {
    if (!existing.has_parent_path() || existing.parent_path() == existing) {
      existing = ".";
      break;
    }
    existing = existing.parent_path();
  }
  if (!fs::is_directory(existing, error)) {
    return fmt::format("{} is not a directory", existing.string());
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    return fmt::format("{} cannot be written by this user", existing.string());
  }
  return std::nullopt;
}

InputCheck check_inputs(const InputCheckInputs& inputs) {
  Findings findings;
  if (inputs.markers) check_markers(inputs, findings);
  if (inputs.workcell) check_workcell(inputs, findings);
  if (inputs.camera) check_camera(*inputs.camera, findings);
  for (const auto& directory : inputs.output_directories) {
    if (const auto problem = directory_write_problem(directory)) {
      findings.mismatch(fmt::format("{}: cannot be written: {}", directory.string(), *problem));
    } else {
      findings.pass(fmt::format("{}: can be written", directory.string()));
    }
  }
  return findings.take();
}

std::vector<std::string> elements_never_seen(const SceneDescription& scene, const PoseStream& stream) {
  std::set<std::string> seen;
  for (const auto& sample : stream.samples) seen.insert(sample.element);
  std::vector<std::string> never;
  for (const auto& element : scene_elements(scene)) {
    if (!seen.contains(element)) never.push_back(element);
  }
  return never;
}

}  // namespace showme
