// libFuzzer harness for received DDS samples: byte 0 picks a topic type, the rest is the CDR
// payload (encapsulation header included) as it arrives on the wire. Cyclone decodes it exactly as
// a reader does (serdata from the serialized bytes, which normalizes and checks the CDR, then
// serdata to the idlc-generated C struct), and what it accepts goes through showme's from_c.
// A rejection by Cyclone or a showme::Error from from_c is the documented outcome; anything else
// escaping, a crash or a sanitizer report is a finding.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "showme/core/error.hpp"
#include "showme/dds/conversions.hpp"
#include "showme/dds/entity.hpp"
#include "showme/dds/participant.hpp"
#include "showme_planning.h"

namespace {

// Outside the ranges the DDS tests pick their private domains from; SHOWME_DOMAIN_ID overrides.
constexpr dds_domainid_t kFuzzDomain = 231;

// One received topic type: the sertype Cyclone's reader uses, and the conversion a showme reader
// (or the planner's replier, for the request and reply messages) applies to a decoded sample.
struct SampleType {
  const dds_topic_descriptor_t* descriptor;
  const char* topic_name;
  std::size_t c_size;
  void (*convert)(const void* sample);
  const ddsi_sertype* sertype = nullptr;
};

template <class CType, class Domain>
void convert(const void* sample) {
  Domain value;
  showme::dds::from_c(*static_cast<const CType*>(sample), value);
}

void convert_plan_request(const void* sample) {
  showme::PlanRequest value;
  showme::dds::from_c(static_cast<const showme_v2_PlanRequestMessage*>(sample)->body, value);
}

void convert_plan_reply(const void* sample) {
  showme::PlanReply value;
  showme::dds::from_c(static_cast<const showme_v2_PlanReplyMessage*>(sample)->body, value);
}

#define SHOWME_FUZZ_TYPE(CType, Domain) \
  SampleType { &CType##_desc, "showme_fuzz_" #CType, sizeof(CType), &convert<CType, showme::Domain> }

std::array<SampleType, 11> sample_types{{
    SHOWME_FUZZ_TYPE(showme_v2_ElementPoses, FramePoses),
    SHOWME_FUZZ_TYPE(showme_v2_SceneGraph, SceneGraph),
    SHOWME_FUZZ_TYPE(showme_v2_Segmentation, Segmentation),
    SHOWME_FUZZ_TYPE(showme_v2_TaskPlan, TaskPlan),
    SHOWME_FUZZ_TYPE(showme_v2_TrajectoryCommand, TrajectoryCommand),
    SHOWME_FUZZ_TYPE(showme_v2_TrajectoryResult, TrajectoryResult),
    SHOWME_FUZZ_TYPE(showme_v2_JointState, JointState),
    SHOWME_FUZZ_TYPE(showme_v2_GripperCommand, GripperCommand),
    SHOWME_FUZZ_TYPE(showme_v2_NodeStatus, NodeStatus),
    SampleType{&showme_v2_PlanRequestMessage_desc, "showme_fuzz_PlanRequestMessage",
               sizeof(showme_v2_PlanRequestMessage), &convert_plan_request},
    SampleType{&showme_v2_PlanReplyMessage_desc, "showme_fuzz_PlanReplyMessage", sizeof(showme_v2_PlanReplyMessage),
               &convert_plan_reply},
}};

#undef SHOWME_FUZZ_TYPE

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "fuzz_dds_samples: %s\n", what.c_str());
  std::abort();
}

// Cyclone 0.10 has no public call returning a topic's sertype, but every serdata a reader hands
// out carries it: write one empty sample locally, take it as serialized data and keep its type.
const ddsi_sertype* sertype_of(const showme::dds::Participant& participant, const SampleType& type) {
  const dds_entity_t topic = dds_create_topic(participant.handle(), type.descriptor, type.topic_name, nullptr, nullptr);
  if (topic < 0) die(std::string("cannot create topic ") + type.topic_name);
  const dds_entity_t reader = dds_create_reader(participant.handle(), topic, nullptr, nullptr);
  const dds_entity_t writer = dds_create_writer(participant.handle(), topic, nullptr, nullptr);
  if (reader < 0 || writer < 0) die(std::string("cannot create a reader and a writer on ") + type.topic_name);
  // Zeroed: null strings and empty sequences, which Cyclone writes as empty.
  const auto empty = std::make_unique<std::byte[]>(type.c_size);
  if (dds_write(writer, empty.get()) < 0) die(std::string("cannot write to ") + type.topic_name);
  ddsi_serdata* serdata = nullptr;
  dds_sample_info_t info{};
  for (int attempt = 0; attempt < 200; ++attempt) {
    if (dds_takecdr(reader, &serdata, 1, &info, DDS_ANY_STATE) == 1) break;
    serdata = nullptr;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (serdata == nullptr) die(std::string("no local sample arrived on ") + type.topic_name);
  const ddsi_sertype* sertype = ddsi_sertype_ref(serdata->type);
  ddsi_serdata_unref(serdata);
  (void)dds_delete(writer);
  (void)dds_delete(reader);
  return sertype;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Never Cyclone's built-in default (every interface, multicast): the project's loopback file.
  if (std::getenv("CYCLONEDDS_URI") == nullptr) {
    ::setenv("CYCLONEDDS_URI", "file://" SHOWME_LOOPBACK_CONFIG, 1);
  }
  try {
    // Lives as long as the process: the sertypes belong to its domain.
    static const showme::dds::Participant participant(showme::dds::domain_id_from_environment(kFuzzDomain));
    for (SampleType& type : sample_types) type.sertype = sertype_of(participant, type);
  } catch (const showme::Error& error) {
    die(error.what());
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const SampleType& type = sample_types[data[0] % sample_types.size()];
  ddsrt_iovec_t iov{};
  iov.iov_base = const_cast<std::uint8_t*>(data + 1);  // Cyclone copies; it never writes here
  iov.iov_len = static_cast<ddsrt_iov_len_t>(size - 1);
  ddsi_serdata* serdata = ddsi_serdata_from_ser_iov(type.sertype, SDK_DATA, 1, &iov, size - 1);
  if (serdata == nullptr) return 0;                                // Cyclone refused the CDR, as a reader would drop it
  const auto sample = std::make_unique<std::byte[]>(type.c_size);  // zeroed, as dds_take's buffers
  const bool decoded = ddsi_serdata_to_sample(serdata, sample.get(), nullptr, nullptr);
  ddsi_serdata_unref(serdata);
  if (!decoded) die("Cyclone accepted the CDR but could not decode it");
  try {
    type.convert(sample.get());
  } catch (const showme::Error&) {}
  dds_sample_free(sample.get(), type.descriptor, DDS_FREE_CONTENTS);
  return 0;
}
