// Any bytes as any TrackGym message: the guarded decoder and the validators
// never crash, and a message that decodes encodes again to bytes its CDR
// layout check takes whole. The first byte picks the message type.
#include <cstdint>
#include <cstdlib>

#include "sample_messages.h"
#include "trackgym/common/cdr_codec.h"
#include "trackgym/common/cdr_layout.h"
#include "trackgym/common/message_validation.h"

namespace trackgym {
namespace {

template <typename Message, typename Validate>
void Exercise(const uint8_t* data, size_t size, Validate validate) {
  Message message;
  if (!DeserializeMessage(data, size, &message)) return;
  (void)validate(message);
  const std::vector<uint8_t> again = SerializeMessage(message);
  size_t consumed = 0;
  if (!CheckCdrEncoding(CdrLayoutOf<Message>(), again.data(), again.size(), &consumed).ok() ||
      consumed != again.size()) {
    std::abort();  // the layout and the generated code disagree
  }
}

}  // namespace
}  // namespace trackgym

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace trackgym;
  if (size == 0) return 0;
  const uint8_t kind = data[0] % 8;
  ++data;
  --size;
  switch (kind) {
    case 0:
      Exercise<msg::Sequence>(data, size, [](const msg::Sequence& s) {
        Status valid = ValidateSequence(s);
        return valid.ok() ? CheckSequenceFitsModel(s, testing::SampleModelContract()) : valid;
      });
      break;
    case 1: Exercise<msg::Weights>(data, size, [](const auto& m) { return ValidateWeights(m); }); break;
    case 2: Exercise<msg::SampleRequest>(data, size, [](const auto& m) { return ValidateSampleRequest(m); }); break;
    case 3: Exercise<msg::SampleBatch>(data, size, [](const auto& m) { return ValidateSampleBatch(m); }); break;
    case 4: Exercise<msg::PriorityUpdate>(data, size, [](const auto& m) { return ValidatePriorityUpdate(m); }); break;
    case 5: Exercise<msg::EpisodeResult>(data, size, [](const auto& m) { return ValidateEpisodeResult(m); }); break;
    case 6: Exercise<msg::Curriculum>(data, size, [](const auto& m) { return ValidateCurriculum(m); }); break;
    default: Exercise<msg::ProcessStatus>(data, size, [](const auto& m) { return ValidateProcessStatus(m); }); break;
  }
  return 0;
}
