#include "showme/dds/qos.hpp"

#include <chrono>

namespace showme::dds {

std::string_view to_string(QosProfile profile) {
  switch (profile) {
    case QosProfile::kStream:
      return "stream";
    case QosProfile::kLive:
      return "live";
    case QosProfile::kLatched:
      return "latched";
    case QosProfile::kCommand:
      return "command";
    case QosProfile::kRequestReply:
      return "request_reply";
  }
  return "unknown";
}

Qos::Qos(QosProfile profile) : qos_(dds_create_qos()) {
  dds_qos_t* qos = qos_.get();
  switch (profile) {
    case QosProfile::kStream:
      dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
      dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
      dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
      break;
    case QosProfile::kLive:
      dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
      break;
    case QosProfile::kLatched:
      dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
    case QosProfile::kCommand:
      dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
      dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
      dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
      // A commander that dies (kill -9, a cable pulled) is noticed within a lease, not the
      // participant's 10 s: the controller holds the arm rather than finish a trajectory nobody
      // watches any more.
      dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC,
                          std::chrono::duration_cast<std::chrono::nanoseconds>(kCommandLivelinessLease).count());
      break;
    case QosProfile::kRequestReply:
      // No lease: a reader asking for one matches only writers that offer it, and a client with
      // another vendor's default QoS (an infinite lease) would never reach the service.
      dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
      dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
      dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
      break;
  }
}

}  // namespace showme::dds
