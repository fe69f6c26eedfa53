#pragma once
// RawSample<Message>: arbitrary bytes published as a sample of Message's
// topic, the way a buggy or hostile writer of another DDS vendor would send
// them: TopicWriter<RawSample<msg::Sequence>> on topics::kExperience puts
// its bytes on the wire verbatim under the type name of msg::Sequence.

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <cstdint>
#include <cstring>
#include <functional>
#include <vector>

#include "trackgym/common/topics.h"

namespace trackgym {
namespace testing {

template <typename Message>
struct RawSample {
  std::vector<uint8_t> bytes;  // encapsulation header first, as on the wire
};

template <typename Message>
class RawPubSubType : public eprosima::fastdds::dds::TopicDataType {
 public:
  RawPubSubType() {
    typename MessageTraits<Message>::PubSubType real;
    setName(real.getName());
    m_typeSize = real.m_typeSize;
    m_isGetKeyDefined = false;
  }

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& bytes = static_cast<RawSample<Message>*>(data)->bytes;
    if (bytes.size() > payload->max_size) return false;
    if (!bytes.empty()) std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<uint32_t>(bytes.size());
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<uint32_t>(static_cast<RawSample<Message>*>(data)->bytes.size()); };
  }
  void* createData() override { return new RawSample<Message>(); }
  void deleteData(void* data) override { delete static_cast<RawSample<Message>*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace testing

template <typename Message>
struct MessageTraits<testing::RawSample<Message>> {
  using PubSubType = testing::RawPubSubType<Message>;
};

}  // namespace trackgym
