#include "trackgym/policy/network_weights.h"

#include <cstring>

#include "trackgym/common/checksum.h"

namespace trackgym::policy {

std::string ArchitectureSignature(const QNetwork& network) {
  std::string layout;
  int64_t count = 0;
  for (const auto& item : network->named_parameters()) {
    layout += item.key() + ":";
    for (int64_t d : item.value().sizes()) layout += std::to_string(d) + ",";
    layout += ";";
    count += item.value().numel();
  }
  char crc[9];
  std::snprintf(crc, sizeof(crc), "%08x", Crc32(layout.data(), layout.size()));
  return "qnet1-" + std::to_string(count) + "-" + crc;
}

WeightsBlob ExportWeights(const QNetwork& network, BlobDtype dtype) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> flat;
  for (const auto& p : network->parameters()) flat.push_back(p.detach().reshape({-1}));
  torch::Tensor all = torch::cat(flat);
  if (dtype == BlobDtype::kFloat16) all = all.to(torch::kHalf);
  all = all.contiguous();
  WeightsBlob blob;
  blob.architecture = ArchitectureSignature(network);
  blob.dtype = dtype;
  blob.num_elements = static_cast<uint64_t>(all.numel());
  blob.bytes.resize(all.numel() * all.element_size());
  std::memcpy(blob.bytes.data(), all.data_ptr(), blob.bytes.size());
  blob.checksum = Crc32(blob.bytes.data(), blob.bytes.size());
  return blob;
}

Status ImportWeights(const WeightsBlob& blob, QNetwork& network) {
  const std::string signature = ArchitectureSignature(network);
  if (blob.architecture != signature) {
    return Status::InvalidArgument("weights are for " + blob.architecture + ", network is " + signature);
  }
  const size_t element = blob.dtype == BlobDtype::kFloat16 ? 2 : 4;
  if (blob.bytes.size() != blob.num_elements * element) {
    return Status::InvalidArgument("weights blob size does not match its element count");
  }
  const auto type = blob.dtype == BlobDtype::kFloat16 ? torch::kHalf : torch::kFloat;
  const torch::Tensor all =
      torch::from_blob(const_cast<uint8_t*>(blob.bytes.data()), {static_cast<int64_t>(blob.num_elements)},
                       torch::TensorOptions().dtype(type))
          .to(torch::kFloat);
  torch::NoGradGuard no_grad;
  int64_t offset = 0;
  for (auto& p : network->parameters()) {
    p.copy_(all.slice(0, offset, offset + p.numel()).view_as(p));
    offset += p.numel();
  }
  return Status::Ok();
}

}  // namespace trackgym::policy
