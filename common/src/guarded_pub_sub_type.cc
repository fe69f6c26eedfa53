#include "trackgym/common/guarded_pub_sub_type.h"

#include <utility>

namespace trackgym {
namespace {
thread_local std::string last_decode_failure;
}  // namespace

std::string TakeDecodeFailure() { return std::exchange(last_decode_failure, std::string()); }

void RecordDecodeFailure(std::string reason) { last_decode_failure = std::move(reason); }

}  // namespace trackgym
