// `showme echo TOPIC`: the samples of one showme topic as JSON lines on stdout, one per sample,
// until --count samples arrived or Ctrl-C. The topic's type comes from its typed descriptor, so a
// name maps to exactly one reader.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "showme/core/message_json.hpp"
#include "showme/dds/domain_option.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/service_runtime.hpp"

namespace showme::cli {
namespace {

struct EchoOptions {
  std::string topic;
  int domain_id{dds::kDomainFromEnvironment};
  std::size_t count{0};
};

// Prints each sample as it is taken and flushes it, so that a pipe sees every line at once. A
// string from the wire that is not UTF-8 is printed with U+FFFD where it is not.
template <class T>
void echo(const dds::ServiceRuntime& runtime, const dds::Topic<T>& topic, std::size_t count) {
  dds::Reader<T> reader(runtime.participant(), topic);
  std::size_t printed = 0;
  while (!runtime.stop_requested() && (count == 0 || printed < count)) {
    (void)reader.wait_for_data(std::chrono::milliseconds(100));
    for (const auto& sample : reader.take()) {
      if (count > 0 && printed == count) break;
      fmt::print("{}\n", message_json(sample).dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
      ++printed;
    }
    std::fflush(stdout);
  }
}

int run_echo(const EchoOptions& options) {
  const dds::ServiceRuntime runtime(options.domain_id);
  dds::topics::for_each_topic([&](const auto& topic) {
    if (topic.name == options.topic) echo(runtime, topic, options.count);
  });
  return EXIT_SUCCESS;
}

std::vector<std::string> topic_names() {
  std::vector<std::string> names;
  dds::topics::for_each_topic([&](const auto& topic) { names.emplace_back(topic.name); });
  return names;
}

}  // namespace

void add_echo_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<EchoOptions>();
  CLI::App* command = app.add_subcommand("echo", "Print the samples of a topic as JSON lines, until --count or Ctrl-C");
  command->add_option("topic", options->topic, "The topic (docs/topics.md)")
      ->required()
      ->check(CLI::IsMember(topic_names()));
  command->add_option("--count", options->count, "Stop after this many samples (0: until Ctrl-C)")
      ->capture_default_str();
  dds::add_domain_option(*command, options->domain_id);
  command->callback([&action, options] { action = [options] { return run_echo(*options); }; });
}

}  // namespace showme::cli
