// `showme topics`: the showme/ topics that have a live writer or reader in the domain, with their
// types and how many writers and readers each has, as Cyclone's discovery reports them after
// listening for a few seconds.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "commands.hpp"
#include "showme/dds/discovery.hpp"
#include "showme/dds/domain_option.hpp"
#include "showme/dds/service_runtime.hpp"

namespace showme::cli {
namespace {

struct TopicsOptions {
  int domain_id{dds::kDomainFromEnvironment};
  double seconds{3.0};
};

int run_topics(const TopicsOptions& options) {
  const dds::ServiceRuntime runtime(options.domain_id);
  dds::Discovery discovery(runtime.participant());
  // Discovery goes on while we wait: endpoints appear as their participants are met.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(options.seconds);
  while (!runtime.stop_requested() && std::chrono::steady_clock::now() < deadline) {
    (void)discovery.topics("showme/");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const auto topics = discovery.topics("showme/");
  if (topics.empty()) {
    fmt::print("no showme/ topic seen on domain {} in {} s\n", runtime.domain(), options.seconds);
    return EXIT_SUCCESS;
  }
  std::size_t name_width = 5;
  std::size_t type_width = 4;
  for (const auto& topic : topics) {
    name_width = std::max(name_width, topic.name.size());
    type_width = std::max(type_width, topic.type.size());
  }
  fmt::print("{:<{}}  {:<{}}  {:>7}  {:>7}\n", "topic", name_width, "type", type_width, "writers", "readers");
  for (const auto& topic : topics) {
    fmt::print("{:<{}}  {:<{}}  {:>7}  {:>7}\n", topic.name, name_width, topic.type, type_width, topic.writers,
               topic.readers);
  }
  return EXIT_SUCCESS;
}

}  // namespace

void add_topics_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<TopicsOptions>();
  CLI::App* command =
      app.add_subcommand("topics", "List the live showme/ topics with their types, writers and readers");
  dds::add_domain_option(*command, options->domain_id);
  command->add_option("--seconds", options->seconds, "How long to listen to discovery")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->callback([&action, options] { action = [options] { return run_topics(*options); }; });
}

}  // namespace showme::cli
