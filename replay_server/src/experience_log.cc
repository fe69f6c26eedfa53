#include "trackgym/replay/experience_log.h"

#include <unistd.h>

#include <algorithm>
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

ExperienceLogWriter::ExperienceLogWriter(const std::string& dir, uint64_t segment_bytes)
    : dir_(dir), segment_bytes_(segment_bytes) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("experience log: cannot create " + dir_ + ": " + ec.message());
  const auto existing = LogSegments(dir_);
  if (!existing.empty()) {
    next_segment_ = std::stoull(fs::path(existing.back()).filename().string().substr(8)) + 1;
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
  if (!file_) return Status::Internal("experience log: cannot open " + path);
  segment_size_ = 0;
  return Status::Ok();
}

Status ExperienceLogWriter::Append(const msg::Sequence& sequence) {
  const std::vector<uint8_t> payload = SerializeMessage(sequence);
  char header[kHeader];
  const uint32_t length = static_cast<uint32_t>(payload.size());
  const uint32_t crc = Crc32(payload.data(), payload.size());
  std::memcpy(header, kMagic, 4);
  std::memcpy(header + 4, &length, 4);
  std::memcpy(header + 8, &crc, 4);
  if (std::fwrite(header, 1, kHeader, file_) != kHeader ||
      std::fwrite(payload.data(), 1, payload.size(), file_) != payload.size() || std::fflush(file_) != 0) {
    return Status::Internal("experience log: write failed");
  }
  segment_size_ += kHeader + payload.size();
  ++records_;
  if (segment_size_ >= segment_bytes_) return OpenNextSegment();
  return Status::Ok();
}

Status ExperienceLogWriter::Flush() {
  if (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0) {
    return Status::Internal("experience log: flush failed");
  }
  return Status::Ok();
}

Status ReadExperienceLog(const std::string& dir, const std::function<bool(msg::Sequence&&)>& on_record,
                         LogReadReport* report) {
  if (!fs::is_directory(dir)) return Status::NotFound("experience log " + dir + " not found");
  for (const std::string& segment : LogSegments(dir)) {
    std::ifstream in(segment, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string data = buffer.str();
    size_t pos = 0;
    auto problem = [&](size_t offset, const std::string& what) {
      report->problems.push_back(segment + " @" + std::to_string(offset) + ": " + what);
    };
    while (pos < data.size()) {
      if (data.size() - pos < kHeader) {
        ++report->torn;
        report->skipped_bytes += data.size() - pos;
        problem(pos, "torn record header at the end of the segment");
        break;
      }
      if (std::memcmp(data.data() + pos, kMagic, 4) != 0) {
        // Lost sync: resume at the next record marker.
        const size_t next = data.find(std::string(kMagic, 4), pos + 1);
        const size_t end = next == std::string::npos ? data.size() : next;
        report->skipped_bytes += end - pos;
        ++report->corrupt;
        problem(pos, "no record marker; skipped " + std::to_string(end - pos) + " bytes");
        pos = end;
        continue;
      }
      uint32_t length = 0, crc = 0;
      std::memcpy(&length, data.data() + pos + 4, 4);
      std::memcpy(&crc, data.data() + pos + 8, 4);
      if (length > kMaxRecord || pos + kHeader + length > data.size()) {
        ++report->torn;
        report->skipped_bytes += data.size() - pos;
        problem(pos, "torn record (length " + std::to_string(length) + " beyond the end)");
        break;
      }
      const auto* payload = reinterpret_cast<const uint8_t*>(data.data() + pos + kHeader);
      msg::Sequence sequence;
      if (Crc32(payload, length) != crc || !DeserializeMessage(payload, length, &sequence)) {
        ++report->corrupt;
        report->skipped_bytes += kHeader + length;
        problem(pos, "corrupt record (CRC mismatch)");
        pos += kHeader + length;
        continue;
      }
      pos += kHeader + length;
      ++report->records;
      if (!on_record(std::move(sequence))) return Status::Ok();
    }
  }
  return Status::Ok();
}

}  // namespace trackgym::replay
