// pipeline_checker DOMAIN DEMONSTRATION WORLD TIMEOUT_S: the test's observer as a process, for a
// test whose services run in network namespaces the test process itself is not in. Prints one
// ready line once its readers exist, watches until the executive's root node has finished and a
// few more world frames came (the world after the last release), then prints what it saw as one
// line of JSON and exits 0; after TIMEOUT_S it prints what it has and exits 1.
#include <chrono>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "pipeline_observer.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: pipeline_checker DOMAIN DEMONSTRATION WORLD TIMEOUT_S\n";
    return 2;
  }
  try {
    const auto domain = static_cast<dds_domainid_t>(std::stoi(argv[1]));
    const std::chrono::seconds timeout{std::stoi(argv[4])};
    showme::testing::PipelineObserver observer(domain, argv[2], argv[3]);
    std::cout << "pipeline_checker: observing domain " << domain << std::endl;
    const bool finished = observer.pump_until([&] { return observer.executive_finished(); }, timeout) &&
                          observer.settle_world(3, std::chrono::seconds(60));
    std::cout << showme::testing::to_json(observer.observation()).dump() << std::endl;
    return finished ? EXIT_SUCCESS : EXIT_FAILURE;
  } catch (const std::exception& error) {
    std::cerr << "pipeline_checker: " << error.what() << "\n";
    return EXIT_FAILURE;
  }
}
