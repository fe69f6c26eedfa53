#include "trackgym/common/guarded_pub_sub_type.h"

#include <string>
#include <utility>
#include <vector>

namespace trackgym {
namespace {
thread_local std::vector<std::string> decode_failures;
}  // namespace

std::vector<std::string> TakeDecodeFailures() {
  return std::exchange(decode_failures, std::vector<std::string>());
}

void RecordDecodeFailure(std::string reason) { decode_failures.push_back(std::move(reason)); }

}  // namespace trackgym
