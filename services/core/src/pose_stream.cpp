#include "showme/core/pose_stream.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <set>
#include <string_view>

#include "showme/core/error.hpp"

namespace showme {
namespace {

constexpr std::array<std::string_view, 10> kColumns{"frame", "time_s", "element", "x",  "y",
                                                    "z",     "qx",     "qy",      "qz", "qw"};

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.remove_suffix(1);
  return text;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

class LineReader {
 public:
  LineReader(const std::string& source, std::size_t line) : source_(source), line_(line) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw InvalidInputError(fmt::format("{}:{}: {}", source_, line_, problem));
  }

  double number(std::string_view field, std::string_view column) const {
    double value = 0.0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || error != std::errc() || end != field.data() + field.size()) {
      fail(fmt::format("column {}: '{}' is not a number", column, field));
    }
    if (!std::isfinite(value)) fail(fmt::format("column {}: {} is not finite", column, field));
    return value;
  }

  std::int64_t integer(std::string_view field, std::string_view column) const {
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || error != std::errc() || end != field.data() + field.size()) {
      fail(fmt::format("column {}: '{}' is not a whole number", column, field));
    }
    return value;
  }

 private:
  const std::string& source_;
  std::size_t line_;
};

}  // namespace

PoseStream read_pose_stream(std::istream& input, const std::string& source_name) {
  PoseStream stream;
  std::string line;
  std::size_t line_number = 0;
  bool header_seen = false;
  std::int64_t current_frame = -1;
  std::set<std::string, std::less<>> elements_in_frame;
  while (std::getline(input, line)) {
    ++line_number;
    const std::string_view text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    const LineReader reader(source_name, line_number);
    const auto fields = split_fields(text);
    if (!header_seen) {
      for (std::size_t i = 0; i < kColumns.size(); ++i) {
        if (i >= fields.size()) reader.fail(fmt::format("header: missing column '{}'", kColumns[i]));
        if (fields[i] != kColumns[i]) {
          reader.fail(fmt::format("header: column {} is '{}', expected '{}'", i + 1, fields[i], kColumns[i]));
        }
      }
      if (fields.size() > kColumns.size())
        reader.fail(fmt::format("header: unexpected column '{}'", fields[kColumns.size()]));
      header_seen = true;
      continue;
    }
    if (fields.size() != kColumns.size()) {
      reader.fail(fmt::format("{} fields, expected {} (frame,time_s,element,x,y,z,qx,qy,qz,qw)", fields.size(),
                              kColumns.size()));
    }
    PoseSample sample;
    sample.source_line = line_number;
    sample.frame = reader.integer(fields[0], "frame");
    if (sample.frame < 0) reader.fail(fmt::format("frame {} is negative", sample.frame));
    sample.time_s = reader.number(fields[1], "time_s");
    sample.element = std::string(fields[2]);
    if (sample.element.empty()) reader.fail("column element: empty name");
    sample.pose.position = {reader.number(fields[3], "x"), reader.number(fields[4], "y"),
                            reader.number(fields[5], "z")};
    const Eigen::Quaterniond orientation(reader.number(fields[9], "qw"), reader.number(fields[6], "qx"),
                                         reader.number(fields[7], "qy"), reader.number(fields[8], "qz"));
    if (std::abs(orientation.norm() - 1.0) > kUnitQuaternionTolerance) {
      reader.fail(fmt::format("quaternion norm {:.6f} is not 1", orientation.norm()));
    }
    sample.pose.orientation = orientation.normalized();
    if (sample.frame < current_frame) {
      reader.fail(fmt::format("frame {} comes after frame {}: frames out of order", sample.frame, current_frame));
    }
    if (sample.frame != current_frame) {
      current_frame = sample.frame;
      elements_in_frame.clear();
    }
    if (!elements_in_frame.insert(sample.element).second) {
      reader.fail(fmt::format("element '{}' appears twice in frame {}", sample.element, sample.frame));
    }
    stream.samples.push_back(std::move(sample));
  }
  if (input.bad()) throw InvalidInputError(fmt::format("{}: read error", source_name));
  if (!header_seen) throw InvalidInputError(fmt::format("{}: empty pose stream (no header line)", source_name));
  if (stream.samples.empty())
    throw InvalidInputError(fmt::format("{}:{}: pose stream has no rows", source_name, line_number));
  return stream;
}

PoseStream read_pose_stream(const std::filesystem::path& path) {
  std::ifstream input(path);
  if (!input) throw InvalidInputError(fmt::format("{}: cannot open the pose stream", path.string()));
  return read_pose_stream(input, path.string());
}

void write_pose_stream(std::ostream& output, const PoseStream& stream) {
  output << "frame,time_s,element,x,y,z,qx,qy,qz,qw\n";
  for (const auto& sample : stream.samples) {
    const auto& p = sample.pose.position;
    const auto& q = sample.pose.orientation;
    output << fmt::format("{},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", sample.frame,
                          sample.time_s, sample.element, p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
  }
}

}  // namespace showme
