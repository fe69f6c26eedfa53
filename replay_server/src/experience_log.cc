#include "trackgym/replay/experience_log.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "trackgym/common/cdr_codec.h"
#include "trackgym/common/checksum.h"

namespace trackgym::replay {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[4] = {'T', 'G', 'X', 'R'};
constexpr size_t kHeader = 12;
constexpr uint32_t kMaxRecord = 1u << 30;

std::string SegmentName(uint64_t n) {
  char name[32];
  std::snprintf(name, sizeof(name), "segment-%06llu.log", static_cast<unsigned long long>(n));
  return name;
}

}  // namespace

std::vector<std::string> LogSegments(const std::string& dir) {
  std::vector<std::string> segments;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("segment-", 0) == 0 && name.size() > 4 && name.substr(name.size() - 4) == ".log") {
      segments.push_back(entry.path().string());
    }
  }
  std::sort(segments.begin(), segments.end());
  return segments;
}

uint64_t SegmentNumber(const std::string& path) {
  return std::stoull(fs::path(path).filename().string().substr(8));  // after "segment-"
}

int RemoveSegmentsBefore(const std::string& dir, uint64_t first_kept) {
  int removed = 0;
  for (const std::string& segment : LogSegments(dir)) {
    std::error_code ec;
    if (SegmentNumber(segment) < first_kept && fs::remove(segment, ec)) ++removed;
  }
  return removed;
}

ExperienceLogWriter::ExperienceLogWriter(const std::string& dir, uint64_t segment_bytes)
    : dir_(dir), segment_bytes_(segment_bytes) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("experience log: cannot create " + dir_ + ": " + ec.message());
  const auto existing = LogSegments(dir_);
  if (!existing.empty()) {
    next_segment_ = SegmentNumber(existing.back()) + 1;
  }
  if (Status s = OpenNextSegment(); !s.ok()) throw std::runtime_error(s.message());
}

ExperienceLogWriter::~ExperienceLogWriter() {
  if (file_) {
    (void)Flush();
    std::fclose(file_);
  }
}

Status ExperienceLogWriter::OpenNextSegment() {
  if (file_) {
    if (Status s = Flush(); !s.ok()) return s;
    std::fclose(file_);
  }
  const std::string path = (fs::path(dir_) / SegmentName(next_segment_++)).string();
  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) return Status::Internal("experience log: cannot open " + path + ": " + std::strerror(errno));
  segment_size_ = 0;
  return Status::Ok();
}

Status ExperienceLogWriter::Append(const msg::Sequence& sequence) {
  // A segment that could not be opened (a full disk) is tried again.
  if (!file_) {
    if (Status s = OpenNextSegment(); !s.ok()) return s;
  }
  const std::vector<uint8_t> payload = SerializeMessage(sequence);
  char header[kHeader];
  const uint32_t length = static_cast<uint32_t>(payload.size());
  const uint32_t crc = Crc32(payload.data(), payload.size());
  std::memcpy(header, kMagic, 4);
  std::memcpy(header + 4, &length, 4);
  std::memcpy(header + 8, &crc, 4);
  if (std::fwrite(header, 1, kHeader, file_) != kHeader ||
      std::fwrite(payload.data(), 1, payload.size(), file_) != payload.size() || std::fflush(file_) != 0) {
    const int error = errno;
    std::clearerr(file_);  // a later append tries again once there is room
    return Status::Internal(std::string("experience log: write failed: ") + std::strerror(error));
  }
  segment_size_ += kHeader + payload.size();
  ++records_;
  if (segment_size_ >= segment_bytes_) return OpenNextSegment();
  return Status::Ok();
}

Status ExperienceLogWriter::StartNewSegment(uint64_t* number) {
  *number = next_segment_;
  return OpenNextSegment();
}

Status ExperienceLogWriter::Flush() {
  if (!file_) return Status::Internal("experience log: no open segment");
  if (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0) {
    const int error = errno;
    std::clearerr(file_);
    return Status::Internal(std::string("experience log: flush failed: ") + std::strerror(error));
  }
  return Status::Ok();
}

namespace {

// Reads one segment's records into `on_record`; false once it said stop.
// A damaged record — no marker, a length beyond the end or over the limit, a
// bad CRC, an undecodable payload — is skipped by searching for the next
// marker after its first byte, never by trusting its length field: one bad
// byte costs that record only. A marker inside a payload is harmless (the
// record it seems to start fails its CRC and the search goes on).
bool ReadSegment(const std::string& segment, const std::string& data,
                 const std::function<bool(msg::Sequence&&)>& on_record, LogReadReport* report) {
  const std::string marker(kMagic, 4);
  size_t pos = 0;
  // Skips from the damaged record at `pos` to the next marker (or the end).
  auto skip_damaged = [&](const std::string& what) {
    const size_t next = data.find(marker, pos + 1);
    const size_t end = next == std::string::npos ? data.size() : next;
    if (next == std::string::npos && what.rfind("torn", 0) == 0) {
      ++report->torn;
    } else {
      ++report->corrupt;
    }
    report->skipped_bytes += end - pos;
    report->problems.push_back(segment + " @" + std::to_string(pos) + ": " + what + "; skipped " +
                               std::to_string(end - pos) + " bytes to " +
                               (next == std::string::npos ? "the end of the segment" : "the next record marker"));
    pos = end;
  };
  while (pos < data.size()) {
    if (data.size() - pos < kHeader) {
      skip_damaged("torn record header");
      continue;
    }
    if (std::memcmp(data.data() + pos, kMagic, 4) != 0) {
      skip_damaged("no record marker");
      continue;
    }
    uint32_t length = 0, crc = 0;
    std::memcpy(&length, data.data() + pos + 4, 4);
    std::memcpy(&crc, data.data() + pos + 8, 4);
    if (length > kMaxRecord || length > data.size() - pos - kHeader) {
      skip_damaged("torn record (length " + std::to_string(length) + " beyond the end)");
      continue;
    }
    const auto* payload = reinterpret_cast<const uint8_t*>(data.data() + pos + kHeader);
    msg::Sequence sequence;
    if (Crc32(payload, length) != crc) {
      skip_damaged("corrupt record (CRC mismatch)");
      continue;
    }
    if (!DeserializeMessage(payload, length, &sequence)) {
      skip_damaged("corrupt record (payload does not decode)");
      continue;
    }
    pos += kHeader + length;
    ++report->records;
    if (!on_record(std::move(sequence))) return false;
  }
  return true;
}

}  // namespace

Status ReadExperienceLog(const std::string& dir, const std::function<bool(msg::Sequence&&)>& on_record,
                         LogReadReport* report, uint64_t first_segment) {
  if (!fs::is_directory(dir)) return Status::NotFound("experience log " + dir + " not found");
  for (const std::string& segment : LogSegments(dir)) {
    if (SegmentNumber(segment) < first_segment) continue;
    std::ifstream in(segment, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (!ReadSegment(segment, buffer.str(), on_record, report)) break;
  }
  return Status::Ok();
}

}  // namespace trackgym::replay
