#include "network_namespaces.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "command_runner.hpp"

namespace showme::testing {
namespace {

using namespace std::chrono_literals;

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const auto& word : words) text += (text.empty() ? "" : " ") + word;
  return text;
}

}  // namespace

std::optional<std::string> usable_ip_command(std::string& why_not) {
  if (::geteuid() != 0) {
    why_not = "network namespaces need root (CI runs the tests as root)";
    return std::nullopt;
  }
  for (const char* candidate : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
    if (!std::filesystem::exists(candidate)) continue;
    const auto listed = run_command(candidate, {"netns", "list"}, 30s);
    if (listed.exit_status == 0) return candidate;
    why_not = std::string(candidate) + " netns list failed: " + listed.standard_error;
    return std::nullopt;
  }
  why_not = "no ip command (iproute2) found";
  return std::nullopt;
}

NetworkNamespaces::NetworkNamespaces(std::string ip, const std::vector<std::string>& hosts) : ip_(std::move(ip)) {
  // Names and the subnet from this process's id, so that runs at once do not meet.
  const auto pid = static_cast<unsigned>(::getpid());
  const std::string stem = "showme-" + std::to_string(pid);
  const std::string subnet = "10." + std::to_string(100 + pid % 100) + "." + std::to_string((pid / 100) % 250) + ".";
  switch_namespace_ = stem + "-switch";
  try {
    run({"netns", "add", switch_namespace_});
    made_.push_back(switch_namespace_);
    run({"-n", switch_namespace_, "link", "add", "switch0", "type", "bridge"});
    run({"-n", switch_namespace_, "link", "set", "switch0", "up"});
    for (std::size_t k = 0; k < hosts.size(); ++k) {
      Host host{hosts[k], stem + "-" + hosts[k], subnet + std::to_string(10 + k)};
      run({"netns", "add", host.namespace_name});
      made_.push_back(host.namespace_name);
      // The switch's end of the link (15 characters at most), the host's end named alike in every host.
      const std::string port = "p" + std::to_string(pid % 1000000) + "-" + std::to_string(k);
      run({"link", "add", port, "netns", switch_namespace_, "type", "veth", "peer", "name", kInterface, "netns",
           host.namespace_name});
      run({"-n", switch_namespace_, "link", "set", port, "master", "switch0", "up"});
      run({"-n", host.namespace_name, "addr", "add", host.address + "/24", "dev", kInterface});
      run({"-n", host.namespace_name, "link", "set", kInterface, "multicast", "off", "up"});
      run({"-n", host.namespace_name, "link", "set", "lo", "up"});
      hosts_.push_back(std::move(host));
    }
  } catch (...) {
    remove_all();  // the destructor does not run for an object whose constructor threw
    throw;
  }
}

NetworkNamespaces::~NetworkNamespaces() { remove_all(); }

void NetworkNamespaces::remove_all() {
  // Deleting a namespace deletes the links in it, and a veth pair goes with either end.
  while (!made_.empty()) {
    const auto result = run_command(ip_, {"netns", "del", made_.back()}, 30s);
    if (result.exit_status != 0) std::cerr << "ip netns del " << made_.back() << ": " << result.standard_error;
    made_.pop_back();
  }
}

const NetworkNamespaces::Host& NetworkNamespaces::host(const std::string& name) const {
  for (const auto& host : hosts_) {
    if (host.name == name) return host;
  }
  throw std::out_of_range("no host " + name);
}

std::vector<std::string> NetworkNamespaces::exec_prefix(const std::string& name) const {
  // The multi-host configuration takes each host's own address from the environment.
  return {ip_, "netns", "exec", host(name).namespace_name, "env", "SHOWME_DDS_INTERFACE=" + host(name).address};
}

void NetworkNamespaces::run(const std::vector<std::string>& arguments) {
  const auto result = run_command(ip_, arguments, 30s);
  if (result.exit_status != 0) {
    throw std::runtime_error("ip " + joined(arguments) + ": exit " + std::to_string(result.exit_status) + ": " +
                             result.standard_error);
  }
}

}  // namespace showme::testing
