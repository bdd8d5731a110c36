// Network namespaces of a test's own, one per host, each with one veth link into a switch
// namespace that bridges them: a small private 10.x network with multicast off, made with `ip` and
// torn down — every namespace, and with it every link — when the guard goes, also on failure.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace showme::testing {

// The `ip` executable when this process may make namespaces with it (root, `ip netns` working);
// else nothing, with the reason in `why_not`.
[[nodiscard]] std::optional<std::string> usable_ip_command(std::string& why_not);

class NetworkNamespaces {
 public:
  struct Host {
    std::string name;  // what the test calls it
    std::string namespace_name;
    std::string address;  // in the test's subnet, on the interface kInterface
  };
  // The interface every host namespace has towards the switch.
  static constexpr const char* kInterface = "dds0";

  // Makes the switch and one namespace per name; throws std::runtime_error naming the failed command.
  NetworkNamespaces(std::string ip, const std::vector<std::string>& hosts);
  ~NetworkNamespaces();
  NetworkNamespaces(const NetworkNamespaces&) = delete;
  NetworkNamespaces& operator=(const NetworkNamespaces&) = delete;

  [[nodiscard]] const std::vector<Host>& hosts() const noexcept { return hosts_; }
  [[nodiscard]] const Host& host(const std::string& name) const;
  // `ip netns exec NS env SHOWME_DDS_INTERFACE=<its address>`: the prefix that runs a command on
  // `name`, with deploy/cyclonedds/multi-host.xml's variable for this host set.
  [[nodiscard]] std::vector<std::string> exec_prefix(const std::string& name) const;

 private:
  void run(const std::vector<std::string>& arguments);
  void remove_all();

  std::string ip_;
  std::string switch_namespace_;
  std::vector<std::string> made_;  // every namespace made so far, deleted in reverse
  std::vector<Host> hosts_;
};

}  // namespace showme::testing
