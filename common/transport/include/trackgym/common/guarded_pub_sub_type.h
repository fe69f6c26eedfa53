#pragma once
// GuardedPubSubType: the generated TopicDataType of a TrackGym message with
// a decoder that cannot crash or balloon the process.
//
// The generated deserialize() lets every fastcdr exception but one escape
// (a boolean byte of 7 aborts the receiving process) and allocates before it
// knows the elements are there. This one checks the payload against the
// message's layout first (cdr_layout.h), catches whatever decoding still
// throws, and on failure leaves a default-constructed message and records
// the reason for this thread. Fast DDS 2.9 then drops the sample without
// saying why and goes on to the next one in the same take, which may return
// a good sample or none; so the taker asks TakeDecodeFailures() right after
// each take on the same thread (TopicReader does).
//
// Thread-safe: Fast DDS decodes on the thread that takes the sample.

#include <fastdds/rtps/common/SerializedPayload.h>

#include <exception>
#include <string>
#include <vector>

#include "trackgym/common/cdr_layout.h"

namespace trackgym {

// Why each guarded decode on this thread that failed since the last call
// failed, oldest first, and clears the list.
std::vector<std::string> TakeDecodeFailures();
void RecordDecodeFailure(std::string reason);

template <typename Message, typename Generated>
class GuardedPubSubType : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    std::string reason = CheckCdrEncoding(CdrLayoutOf<Message>(), payload->data, payload->length).message();
    if (reason.empty()) {
      try {
        if (!Generated::deserialize(payload, data)) reason = "decoder ran out of bytes";
      } catch (const std::exception& e) {
        reason = std::string("decoder threw: ") + e.what();
      }
    }
    if (reason.empty()) return true;
    *static_cast<Message*>(data) = Message();  // never a half-decoded message
    RecordDecodeFailure(std::move(reason));
    return false;
  }
};

}  // namespace trackgym
