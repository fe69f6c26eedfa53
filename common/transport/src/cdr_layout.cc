#include "trackgym/common/cdr_layout.h"

namespace trackgym {
namespace {

using Kind = CdrField::Kind;

constexpr CdrField U8(const char* name) { return {name, Kind::kPrimitive, 1}; }
constexpr CdrField U16(const char* name) { return {name, Kind::kPrimitive, 2}; }
constexpr CdrField U32(const char* name) { return {name, Kind::kPrimitive, 4}; }
constexpr CdrField U64(const char* name) { return {name, Kind::kPrimitive, 8}; }
constexpr CdrField Bool(const char* name) { return {name, Kind::kBoolean, 1}; }
constexpr CdrField Text(const char* name) { return {name, Kind::kString, 1}; }
constexpr CdrField Seq(const char* name, uint8_t element_size) {
  return {name, Kind::kPrimitiveSequence, element_size};
}
constexpr CdrField Structs(const char* name, const CdrStruct& element) {
  return {name, Kind::kStructSequence, 0, &element};
}

const CdrStruct kFrame{{U8("codec"), U8("dtype"), U16("height"), U16("width"), U16("channels"),
                        U32("raw_size"), Seq("data", 1)}};

const CdrStruct kSequence{{U32("schema_version"), U32("actor_id"), U64("episode_id"), U32("sequence_index"),
     U32("first_step"), U32("num_steps"), U32("history_frames"), U64("weights_version"),
     Seq("lstm_h", 4), Seq("lstm_c", 4), Structs("depth_frames", kFrame),
     Structs("rgb_frames", kFrame), U32("vector_dim"), Seq("vector_obs", 4), Seq("actions", 1),
     Seq("rewards", 4), Seq("discounts", 4), Seq("step_end", 1), U32("initial_priority")}};

const CdrStruct kActorAck{{U32("actor_id"), U64("episode_id"), U32("sequence_index")}};

const CdrStruct kExperienceAcks{{U32("schema_version"), U64("server_incarnation"), Structs("acks", kActorAck)}};

const CdrStruct kCounter{{Text("name"), U64("value")}};

// Fixed-size fields are checked by size alone: a float reads like a u32.
const CdrStruct kWeights{{U32("schema_version"), U64("version"), U64("learner_step"),
                          U64("publish_time_ns"), U64("learner_incarnation"), Text("architecture"),
                          U8("dtype"),
                          U64("num_elements"), U32("checksum"), Seq("blob", 1)}};

const CdrStruct kSampleRequest{{U32("schema_version"), Text("learner_id"), U64("request_id"),
                                U32("batch_size"), U32("credits")}};

const CdrStruct kSampleBatch{{U32("schema_version"), Text("learner_id"), U64("request_id"),
                              U64("table_size"), Seq("keys", 8), Seq("probabilities", 8),
                              Seq("importance_weights", 8), Structs("sequences", kSequence)}};

const CdrStruct kPriorityUpdate{{U32("schema_version"), Text("learner_id"), Seq("keys", 8),
                                 Seq("priorities", 8)}};

const CdrStruct kEpisodeResult{{U32("schema_version"), U32("actor_id"), U64("episode_id"),
                                U64("episode_return"), U32("steps"), Bool("success"),
                                U8("termination"), U64("weights_version"),
                                U32("curriculum_level"), Bool("target_hovered")}};

const CdrStruct kCurriculum{{U32("schema_version"), U32("level"), U64("success_rate"),
                             U64("episodes")}};

const CdrStruct kProcessStatus{{U32("schema_version"), Text("role"), Text("instance"),
                                Text("host"), U32("pid"), U64("uptime_s"),
                                Structs("counters", kCounter)}};

const CdrStruct kRunInvitation{{U32("schema_version"), Text("run_id"), Text("server_host"),
                                Text("config_yaml"), Bool("ended"), U32("actor_slots"), U32("free_slots")}};

const CdrStruct kJoinRequest{{U32("schema_version"), Text("run_id"), U64("request_id"), Text("host"),
                              U32("count")}};

const CdrStruct kJoinGrant{{U32("schema_version"), Text("run_id"), U64("request_id"), Seq("actor_ids", 4),
                            U32("num_actors"), Text("refusal")}};

// Walks a CDR body (after the encapsulation header), aligning each
// primitive to its size from the body's start as fastcdr does.
class CdrWalker {
 public:
  CdrWalker(const uint8_t* body, size_t size, bool little_endian)
      : body_(body), size_(size), little_endian_(little_endian) {}

  size_t position() const { return position_; }

  // Empty, or "<path of the field>: <reason>", e.g. "depth_frames[].data: ...".
  std::string Walk(const CdrStruct& layout, const std::string& path_prefix = "") {
    for (const CdrField& field : layout.fields) {
      std::string error = WalkField(field, path_prefix + field.name);
      if (!error.empty()) return error;
    }
    return {};
  }

 private:
  std::string WalkField(const CdrField& field, const std::string& path) {
    const std::string reason = WalkValue(field, path);
    if (reason.empty() || field.kind == Kind::kStructSequence) return reason;
    return path + ": " + reason;
  }

  // Empty, or why the field does not decode (a struct sequence's reason
  // names its element's field itself).
  std::string WalkValue(const CdrField& field, const std::string& path) {
    switch (field.kind) {
      case Kind::kPrimitive:
        Align(field.size);
        return Skip(field.size) ? std::string() : "ends early";
      case Kind::kBoolean: {
        if (position_ >= size_) return "ends early";
        const uint8_t value = body_[position_++];
        return value <= 1 ? std::string() : "boolean neither 0 nor 1";
      }
      case Kind::kString: {
        uint32_t length = 0;
        if (!ReadLength(&length)) return "ends early";
        return Skip(length) ? std::string() : "length beyond the payload";
      }
      case Kind::kPrimitiveSequence: {
        uint32_t count = 0;
        if (!ReadLength(&count)) return "ends early";
        if (count == 0) return {};
        Align(field.size);
        if (count > Remaining() / field.size) return "length beyond the payload";
        position_ += static_cast<size_t>(count) * field.size;
        return {};
      }
      case Kind::kStructSequence: {
        uint32_t count = 0;
        if (!ReadLength(&count)) return path + ": ends early";
        // Every element takes at least one byte: fail before walking them.
        if (count > Remaining()) return path + ": length beyond the payload";
        for (uint32_t i = 0; i < count; ++i) {
          std::string error = Walk(*field.element, path + "[].");
          if (!error.empty()) return error;
        }
        return {};
      }
    }
    return "unknown field kind";
  }

  size_t Remaining() const { return position_ <= size_ ? size_ - position_ : 0; }

  void Align(size_t alignment) {
    const size_t misalignment = position_ % alignment;
    if (misalignment != 0) position_ += alignment - misalignment;
  }

  bool Skip(size_t bytes) {
    if (bytes > Remaining()) return false;
    position_ += bytes;
    return true;
  }

  bool ReadLength(uint32_t* value) {
    Align(4);
    if (Remaining() < 4) return false;
    const uint8_t* p = body_ + position_;
    *value = little_endian_ ? (uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 |
                               uint32_t{p[3]} << 24)
                            : (uint32_t{p[3]} | uint32_t{p[2]} << 8 | uint32_t{p[1]} << 16 |
                               uint32_t{p[0]} << 24);
    position_ += 4;
    return true;
  }

  const uint8_t* body_;
  size_t size_;
  bool little_endian_;
  size_t position_ = 0;
};

constexpr size_t kEncapsulationSize = 4;
constexpr uint8_t kCdrBigEndian = 0;
constexpr uint8_t kCdrLittleEndian = 1;

}  // namespace

template <> const CdrStruct& CdrLayoutOf<msg::Sequence>() { return kSequence; }
template <> const CdrStruct& CdrLayoutOf<msg::Weights>() { return kWeights; }
template <> const CdrStruct& CdrLayoutOf<msg::SampleRequest>() { return kSampleRequest; }
template <> const CdrStruct& CdrLayoutOf<msg::SampleBatch>() { return kSampleBatch; }
template <> const CdrStruct& CdrLayoutOf<msg::PriorityUpdate>() { return kPriorityUpdate; }
template <> const CdrStruct& CdrLayoutOf<msg::EpisodeResult>() { return kEpisodeResult; }
template <> const CdrStruct& CdrLayoutOf<msg::Curriculum>() { return kCurriculum; }
template <> const CdrStruct& CdrLayoutOf<msg::ProcessStatus>() { return kProcessStatus; }
template <> const CdrStruct& CdrLayoutOf<msg::ExperienceAcks>() { return kExperienceAcks; }
template <> const CdrStruct& CdrLayoutOf<msg::RunInvitation>() { return kRunInvitation; }
template <> const CdrStruct& CdrLayoutOf<msg::JoinRequest>() { return kJoinRequest; }
template <> const CdrStruct& CdrLayoutOf<msg::JoinGrant>() { return kJoinGrant; }

Status CheckCdrEncoding(const CdrStruct& layout, const uint8_t* payload, size_t size, size_t* consumed) {
  if (size < kEncapsulationSize) return Status::InvalidArgument("no encapsulation header");
  if (payload[0] != 0 || (payload[1] != kCdrBigEndian && payload[1] != kCdrLittleEndian)) {
    return Status::InvalidArgument("not a plain CDR encapsulation");
  }
  CdrWalker walker(payload + kEncapsulationSize, size - kEncapsulationSize,
                   payload[1] == kCdrLittleEndian);
  std::string error = walker.Walk(layout);
  if (consumed != nullptr) *consumed = kEncapsulationSize + walker.position();
  return error.empty() ? Status::Ok() : Status::InvalidArgument(std::move(error));
}

}  // namespace trackgym
