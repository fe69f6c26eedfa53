// The CDR pre-check and the guarded decoder: every message's layout matches
// what fastddsgen's code writes, and no damage to the bytes gets past them
// or throws.
#include "trackgym/common/cdr_layout.h"

#include <gtest/gtest.h>

#include <cstring>

#include "log_guard.h"
#include "sample_messages.h"
#include "trackgym/common/cdr_codec.h"

namespace trackgym::testing {
namespace {

template <typename Message>
class CdrLayoutTest : public TrackGymTest {};

template <typename Message>
Message FullMessage();
template <> msg::Sequence FullMessage() { return MakeSequence(1, 3); }
template <> msg::Weights FullMessage() { return MakeWeights(1, 7, 33); }
template <> msg::SampleRequest FullMessage() { return MakeSampleRequest(1, 2); }
template <> msg::SampleBatch FullMessage() { return MakeSampleBatch(1, 2, 3); }
template <> msg::PriorityUpdate FullMessage() { return MakePriorityUpdate(1, 2, 5); }
template <> msg::EpisodeResult FullMessage() { return MakeEpisodeResult(1, 2); }
template <> msg::Curriculum FullMessage() { return MakeCurriculum(1, 2); }
template <> msg::ProcessStatus FullMessage() { return MakeProcessStatus(1, 2); }
template <> msg::ExperienceAcks FullMessage() { return MakeExperienceAcks(1, 2); }
template <> msg::RunInvitation FullMessage() { return MakeRunInvitation(1, 2); }
template <> msg::JoinRequest FullMessage() { return MakeJoinRequest(1, 2); }
template <> msg::JoinGrant FullMessage() { return MakeJoinGrant(1, 2); }

using MessageTypes = ::testing::Types<msg::Sequence, msg::Weights, msg::SampleRequest, msg::SampleBatch,
                                      msg::PriorityUpdate, msg::EpisodeResult, msg::Curriculum,
                                      msg::ProcessStatus, msg::ExperienceAcks, msg::RunInvitation,
                                      msg::JoinRequest, msg::JoinGrant>;
TYPED_TEST_SUITE(CdrLayoutTest, MessageTypes);

// Fails when a layout in cdr_layout.cc and its .idl drift apart: the walk
// must end exactly where fastcdr's encoding ends.
TYPED_TEST(CdrLayoutTest, TheLayoutWalksTheWholeEncodingOfAFullMessage) {
  const std::vector<uint8_t> bytes = SerializeMessage(FullMessage<TypeParam>());
  size_t consumed = 0;
  EXPECT_TRUE(CheckCdrEncoding(CdrLayoutOf<TypeParam>(), bytes.data(), bytes.size(), &consumed).ok());
  EXPECT_EQ(consumed, bytes.size());
  TypeParam decoded;
  EXPECT_TRUE(DeserializeMessage(bytes.data(), bytes.size(), &decoded));
  EXPECT_EQ(decoded, FullMessage<TypeParam>());
}

TYPED_TEST(CdrLayoutTest, EveryTruncationIsRefusedWithAReasonAndLeavesADefaultMessage) {
  const std::vector<uint8_t> bytes = SerializeMessage(FullMessage<TypeParam>());
  for (size_t size = 0; size < bytes.size(); ++size) {
    TypeParam decoded = FullMessage<TypeParam>();
    std::string reason;
    ASSERT_FALSE(DeserializeMessage(bytes.data(), size, &decoded, &reason)) << size << " bytes";
    EXPECT_FALSE(reason.empty());
    EXPECT_EQ(decoded, TypeParam());
  }
}

// Byte offset of Sequence.depth_frames' length in the encoding of a
// sequence without LSTM state: the 4-byte header, eight fixed fields (40
// bytes with alignment) and two empty float sequences.
constexpr size_t kDepthFramesLengthOffset = 4 + 40 + 4 + 4;

msg::Sequence SequenceWithoutLstm() {
  msg::Sequence sequence = MakeSequence(1, 4);
  sequence.lstm_h().clear();
  sequence.lstm_c().clear();
  return sequence;
}

uint32_t LittleEndianU32(const std::vector<uint8_t>& bytes, size_t offset) {
  uint32_t value;
  std::memcpy(&value, bytes.data() + offset, 4);
  return value;
}

class CdrDamageTest : public TrackGymTest {};

// One length that claims the rest of a large payload in elements: fastcdr
// would allocate sizeof(Frame) bytes per payload byte before failing.
TEST_F(CdrDamageTest, AStructSequenceLengthBeyondItsElementsIsRefusedBeforeDecoding) {
  msg::Sequence sequence = SequenceWithoutLstm();
  sequence.actions().assign(4 << 20, 1);  // a 4 MiB payload
  std::vector<uint8_t> bytes = SerializeMessage(sequence);
  ASSERT_EQ(LittleEndianU32(bytes, kDepthFramesLengthOffset), sequence.depth_frames().size());
  const uint32_t rest = static_cast<uint32_t>(bytes.size() - kDepthFramesLengthOffset - 4);
  std::memcpy(bytes.data() + kDepthFramesLengthOffset, &rest, 4);
  EXPECT_EQ(CheckCdrEncoding(CdrLayoutOf<msg::Sequence>(), bytes.data(), bytes.size()).message(),
            "depth_frames[].data: length beyond the payload");
  const uint32_t too_many = rest + 1;
  std::memcpy(bytes.data() + kDepthFramesLengthOffset, &too_many, 4);
  EXPECT_EQ(CheckCdrEncoding(CdrLayoutOf<msg::Sequence>(), bytes.data(), bytes.size()).message(),
            "depth_frames: length beyond the payload");
}

TEST_F(CdrDamageTest, AFloatSequenceLongerThanItsBytesIsRefused) {
  msg::Sequence sequence = SequenceWithoutLstm();
  sequence.depth_frames().clear();
  sequence.rgb_frames().clear();
  std::vector<uint8_t> bytes = SerializeMessage(sequence);
  // lstm_h's length: one float per remaining byte passes fastcdr's own check.
  const size_t lstm_h_offset = kDepthFramesLengthOffset - 8;
  const uint32_t rest = static_cast<uint32_t>(bytes.size() - lstm_h_offset - 4);
  std::memcpy(bytes.data() + lstm_h_offset, &rest, 4);
  std::string reason;
  msg::Sequence decoded;
  EXPECT_FALSE(DeserializeMessage(bytes.data(), bytes.size(), &decoded, &reason));
  EXPECT_EQ(reason, "lstm_h: length beyond the payload");
}

// The generated decoder throws on a boolean byte other than 0 or 1, which
// used to abort the receiving process.
TEST_F(CdrDamageTest, ABooleanThatIsNeitherZeroNorOneIsRefusedWithoutThrowing) {
  msg::EpisodeResult result = MakeEpisodeResult(1, 2);
  std::vector<uint8_t> bytes = SerializeMessage(result);
  // header, schema_version, actor_id, episode_id, episode_return, steps.
  const size_t success_offset = 4 + 4 + 4 + 8 + 8 + 4;
  ASSERT_EQ(bytes[success_offset], result.success() ? 1 : 0);
  bytes[success_offset] = 7;
  std::string reason;
  msg::EpisodeResult decoded;
  EXPECT_NO_THROW(EXPECT_FALSE(DeserializeMessage(bytes.data(), bytes.size(), &decoded, &reason)));
  EXPECT_EQ(reason, "success: boolean neither 0 nor 1");
}

TEST_F(CdrDamageTest, AnEncapsulationOtherThanPlainCdrIsRefused) {
  std::vector<uint8_t> bytes = SerializeMessage(MakeCurriculum(1, 2));
  bytes[1] = 3;  // PL_CDR_LE: a parameter list, not our @final types
  EXPECT_EQ(CheckCdrEncoding(CdrLayoutOf<msg::Curriculum>(), bytes.data(), bytes.size()).message(),
            "not a plain CDR encapsulation");
}

// Another vendor may write big-endian: lengths are read in the byte order
// the header names.
TEST_F(CdrDamageTest, ABigEndianEncodingIsWalkedInItsOwnByteOrder) {
  const std::vector<uint8_t> big_endian_request{
      0, 0, 0, 0,                     // CDR_BE
      0, 0, 0, 1,                     // schema_version
      0, 0, 0, 3, 'a', 'b', 0,        // learner_id "ab"
      0, 0, 0, 0, 0,                  // padding to 8
      0, 0, 0, 0, 0, 0, 0, 9,         // request_id
      0, 0, 0, 32, 0, 0, 0, 2};       // batch_size, credits
  size_t consumed = 0;
  EXPECT_TRUE(CheckCdrEncoding(CdrLayoutOf<msg::SampleRequest>(), big_endian_request.data(),
                             big_endian_request.size(), &consumed).ok());
  EXPECT_EQ(consumed, big_endian_request.size());
  msg::SampleRequest decoded;
  ASSERT_TRUE(DeserializeMessage(big_endian_request.data(), big_endian_request.size(), &decoded));
  EXPECT_EQ(decoded.learner_id(), "ab");
  EXPECT_EQ(decoded.request_id(), 9u);
  EXPECT_EQ(decoded.credits(), 2u);
}

}  // namespace
}  // namespace trackgym::testing
