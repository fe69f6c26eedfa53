#include "trackgym/policy/weights_message.h"

#include <chrono>

namespace trackgym::policy {

uint64_t SystemTimeNs() {
  return static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

msg::Weights ToWeightsMessage(WeightsBlob&& blob, uint64_t version, uint64_t learner_step) {
  msg::Weights m;
  m.schema_version(msg::WIRE_SCHEMA_VERSION);
  m.version(version);
  m.learner_step(learner_step);
  m.architecture(std::move(blob.architecture));
  m.dtype(static_cast<uint8_t>(blob.dtype));
  m.num_elements(blob.num_elements);
  m.checksum(blob.checksum);
  m.blob(std::move(blob.bytes));
  m.publish_time_ns(SystemTimeNs());
  return m;
}

WeightsBlob FromWeightsMessage(msg::Weights&& m) {
  WeightsBlob blob;
  blob.architecture = m.architecture();
  blob.dtype = static_cast<BlobDtype>(m.dtype());
  blob.num_elements = m.num_elements();
  blob.checksum = m.checksum();
  blob.bytes = std::move(m.blob());
  return blob;
}

}  // namespace trackgym::policy
