// A generated C sample that owns what to_c allocated inside it, released on destruction.
#pragma once

#include <dds/dds.h>

namespace showme::dds::detail {

template <class CType>
class OwnedSample {
 public:
  explicit OwnedSample(const dds_topic_descriptor_t* descriptor) : descriptor_(descriptor) {}
  ~OwnedSample() { dds_sample_free(&value_, descriptor_, DDS_FREE_CONTENTS); }
  OwnedSample(const OwnedSample&) = delete;
  OwnedSample& operator=(const OwnedSample&) = delete;

  [[nodiscard]] CType& get() noexcept { return value_; }

 private:
  const dds_topic_descriptor_t* descriptor_;
  CType value_{};
};

}  // namespace showme::dds::detail
