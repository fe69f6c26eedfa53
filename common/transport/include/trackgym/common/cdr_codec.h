#pragma once
// A TrackGym message to and from its CDR bytes (what goes on the wire), for
// checkpoints, logs and byte-exact comparisons. Thread-safe. O(size).

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "trackgym/common/topics.h"

namespace trackgym {

template <typename Message>
std::vector<uint8_t> SerializeMessage(const Message& message) {
  typename MessageTraits<Message>::PubSubType type;
  auto* data = const_cast<Message*>(&message);  // the DDS API takes void*; it only reads
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  type.serialize(data, &payload);
  return std::vector<uint8_t>(payload.data, payload.data + payload.length);
}

// false when the bytes are not a valid encoding of Message (then `*reason`,
// when given, says why, and `*out` is default-constructed). Never throws on
// any bytes, and allocates at most a small multiple of `size`.
template <typename Message>
bool DeserializeMessage(const uint8_t* bytes, size_t size, Message* out,
                        std::string* reason = nullptr) {
  if (size > std::numeric_limits<uint32_t>::max()) {  // more than a DDS payload can hold
    if (reason != nullptr) *reason = "larger than any DDS payload";
    *out = Message();
    return false;
  }
  typename MessageTraits<Message>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, bytes, size);
  payload.length = static_cast<uint32_t>(size);
  (void)TakeDecodeFailures();  // ones left by a decode elsewhere on this thread
  if (type.deserialize(&payload, out)) return true;
  std::vector<std::string> failures = TakeDecodeFailures();
  if (reason != nullptr && !failures.empty()) *reason = std::move(failures.back());
  return false;
}

}  // namespace trackgym
