// The QoS profiles of showme's topics, named once. docs/topics.md says which topic uses which.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <memory>
#include <string_view>

namespace showme::dds {

enum class QosProfile {
  kStream,        // per-frame streams from a file: reliable, keep all, volatile; every sample arrives
  kLive,          // live per-frame data: best effort, keep last 1; the latest sample wins
  kLatched,       // state a late joiner needs: reliable, transient local, keep last 1 per instance
  kCommand,       // arm and gripper commands, their results: reliable, keep all, volatile, leased
  kRequestReply,  // request/reply: as kCommand with default liveliness, so that any client matches
};

// How long a command writer may be silent before its readers count it lost (automatic
// liveliness: its participant asserts it, so only a dead or cut-off process lapses).
inline constexpr std::chrono::milliseconds kCommandLivelinessLease{1000};

[[nodiscard]] std::string_view to_string(QosProfile profile);

class Qos {
 public:
  explicit Qos(QosProfile profile);
  [[nodiscard]] const dds_qos_t* get() const noexcept { return qos_.get(); }

 private:
  struct Deleter {
    void operator()(dds_qos_t* qos) const noexcept { dds_delete_qos(qos); }
  };
  std::unique_ptr<dds_qos_t, Deleter> qos_;
};

}  // namespace showme::dds
