#pragma once
// The CDR layout of each TrackGym message (idl/*.idl, field by field) and a
// check of a payload against it, done before the generated code decodes it.
//
// Why: fastcdr bounds a sequence's length only by the bytes left, one byte
// per element, so a sequence of structs (or of floats) whose length equals
// the rest of the payload makes the decoder allocate sizeof(element) times
// the sample before it fails. This check visits every field and every
// element without allocating, so a payload it accepts holds every element
// it declares, and decoding it allocates at most sizeof(T) / (encoded size
// of T) times its size (< 4 for our types). It also rejects what the
// generated code throws on (a boolean byte other than 0 or 1).
//
// Thread-safe; O(payload size) (octet sequences are skipped whole).
// The round-trip tests in tests/common/cdr_layout_test.cc fail when a
// layout here and its .idl drift apart.

#include <trackgym/msg/Experience.h>
#include <trackgym/msg/Lobby.h>
#include <trackgym/msg/Sampling.h>
#include <trackgym/msg/Telemetry.h>
#include <trackgym/msg/Weights.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "trackgym/common/status.h"

namespace trackgym {

struct CdrStruct;

struct CdrField {
  enum class Kind : uint8_t { kPrimitive, kBoolean, kString, kPrimitiveSequence, kStructSequence };
  const char* name;
  Kind kind;
  uint8_t size = 0;                     // primitive or sequence element: 1, 2, 4 or 8 bytes
  const CdrStruct* element = nullptr;   // kStructSequence only
};

struct CdrStruct {
  std::vector<CdrField> fields;  // in IDL order
};

// The layout of `Message` as idl/*.idl declares it.
template <typename Message>
const CdrStruct& CdrLayoutOf();

template <> const CdrStruct& CdrLayoutOf<msg::Sequence>();
template <> const CdrStruct& CdrLayoutOf<msg::Weights>();
template <> const CdrStruct& CdrLayoutOf<msg::SampleRequest>();
template <> const CdrStruct& CdrLayoutOf<msg::SampleBatch>();
template <> const CdrStruct& CdrLayoutOf<msg::PriorityUpdate>();
template <> const CdrStruct& CdrLayoutOf<msg::EpisodeResult>();
template <> const CdrStruct& CdrLayoutOf<msg::Curriculum>();
template <> const CdrStruct& CdrLayoutOf<msg::ProcessStatus>();
template <> const CdrStruct& CdrLayoutOf<msg::ExperienceAcks>();
template <> const CdrStruct& CdrLayoutOf<msg::RunInvitation>();
template <> const CdrStruct& CdrLayoutOf<msg::JoinRequest>();
template <> const CdrStruct& CdrLayoutOf<msg::JoinGrant>();

// Ok when `payload` (4-byte encapsulation header first, plain CDR, either
// byte order) holds a complete encoding of `layout`; else kInvalidArgument
// saying why not, naming the field (a short fixed text: fit to be a
// counter's name). Bytes after the
// encoding are allowed (padding, or fields of a newer writer) and counted in
// `*consumed` when given: the bytes the encoding takes, header included.
Status CheckCdrEncoding(const CdrStruct& layout, const uint8_t* payload, size_t size, size_t* consumed = nullptr);

}  // namespace trackgym
