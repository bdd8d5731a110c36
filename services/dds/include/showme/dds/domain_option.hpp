// The --domain option of every DDS program (domain_of() in service_runtime.hpp says what it
// means). Header-only, like program_command_line.hpp: the programs link CLI11.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "showme/dds/service_runtime.hpp"

namespace showme::dds {

// Adds --domain (0–232) into `domain_id`, left at kDomainFromEnvironment when not given.
inline CLI::Option* add_domain_option(CLI::App& app, int& domain_id) {
  return app.add_option("--domain", domain_id, "DDS domain id (default: SHOWME_DOMAIN_ID or 0)")
      ->check(CLI::Range(0, 232));
}

// Adds --domain (0–232) into `domain_id` with `description`, its current value shown as the
// default: for a program that keeps a domain of its own (a benchmark's).
inline CLI::Option* add_domain_option(CLI::App& app, int& domain_id, const std::string& description) {
  return app.add_option("--domain", domain_id, description)->check(CLI::Range(0, 232))->capture_default_str();
}

}  // namespace showme::dds
