#include "trackgym/common/message_validation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

#include "sample_messages.h"
#include "trackgym/common/checksum.h"
#include "trackgym/common/wire_enums.h"

namespace trackgym {
namespace {

using testing::MakeExperienceAcks;
using testing::MakeEpisodeResult;
using testing::MakeJoinGrant;
using testing::MakeJoinRequest;
using testing::MakePriorityUpdate;
using testing::MakeRunInvitation;
using testing::MakeSampleBatch;
using testing::MakeSampleRequest;
using testing::MakeSequence;
using testing::MakeWeights;
using testing::SampleModelContract;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct SequenceCase {
  const char* name;
  std::function<void(msg::Sequence&)> corrupt;
  const char* reason;
};

class SequenceValidationTest : public ::testing::TestWithParam<SequenceCase> {};

TEST(SequenceValidation, GeneratedSequencesAreValid) {
  for (uint64_t i = 0; i < 20; ++i) EXPECT_TRUE(ValidateSequence(MakeSequence(1, i)).ok()) << i;
  testing::SequenceShape no_rgb;
  no_rgb.rgb = false;
  EXPECT_TRUE(ValidateSequence(MakeSequence(1, 0, no_rgb)).ok());
}

TEST_P(SequenceValidationTest, RejectsWithReason) {
  msg::Sequence s = MakeSequence(1, 3);
  GetParam().corrupt(s);
  EXPECT_EQ(ValidateSequence(s).message(), GetParam().reason);
}

INSTANTIATE_TEST_SUITE_P(
    Corruptions, SequenceValidationTest,
    ::testing::Values(
        SequenceCase{"schema", [](auto& s) { s.schema_version(99); }, "bad schema version"},
        SequenceCase{"zero_steps", [](auto& s) { s.num_steps(0); }, "bad num_steps"},
        SequenceCase{"steps_vs_frames", [](auto& s) { s.num_steps(s.num_steps() + 1); },
                     "wrong number of depth frames"},
        SequenceCase{"frame_shape", [](auto& s) { s.depth_frames()[1].height(5); },
                     "frame raw_size does not match shape"},
        SequenceCase{"inconsistent_shape",
                     [](auto& s) {
                       auto& f = s.rgb_frames()[4];
                       f.height(static_cast<uint16_t>(f.height() * 2));
                       f.width(static_cast<uint16_t>(f.width() / 2));
                     },
                     "inconsistent rgb frames shape"},
        SequenceCase{"zstd_size", [](auto& s) { s.depth_frames()[0].data().resize(3); },
                     "corrupt zstd frame"},
        SequenceCase{"codec", [](auto& s) { s.depth_frames()[0].codec(7); }, "unknown frame codec"},
        SequenceCase{"dtype", [](auto& s) { s.depth_frames()[0].dtype(9); }, "unknown frame dtype"},
        SequenceCase{"rgb_count", [](auto& s) { s.rgb_frames().pop_back(); },
                     "wrong number of rgb frames"},
        SequenceCase{"vector_len", [](auto& s) { s.vector_obs().pop_back(); },
                     "wrong vector_obs length"},
        SequenceCase{"vector_nan", [](auto& s) { s.vector_obs()[3] = kNaN; },
                     "non-finite vector observation"},
        SequenceCase{"actions_len", [](auto& s) { s.actions().push_back(0); },
                     "wrong actions length"},
        SequenceCase{"action_range", [](auto& s) { s.actions()[0] = 6; }, "action out of range"},
        SequenceCase{"rewards_len", [](auto& s) { s.rewards().pop_back(); },
                     "wrong rewards length"},
        SequenceCase{"reward_nan", [](auto& s) { s.rewards()[0] = kNaN; },
                     "NaN or infinite reward"},
        SequenceCase{"reward_inf",
                     [](auto& s) { s.rewards()[0] = std::numeric_limits<float>::infinity(); },
                     "NaN or infinite reward"},
        SequenceCase{"discount", [](auto& s) { s.discounts()[0] = 1.5f; },
                     "discount outside [0, 1]"},
        SequenceCase{"step_end", [](auto& s) { s.step_end()[0] = 3; }, "unknown step_end value"},
        SequenceCase{"lstm_size", [](auto& s) { s.lstm_c().pop_back(); }, "bad lstm state size"},
        SequenceCase{"lstm_nan", [](auto& s) { s.lstm_h()[0] = kNaN; }, "non-finite lstm state"},
        SequenceCase{"priority", [](auto& s) { s.initial_priority(-1); }, "bad initial priority"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(WeightsValidation, ChecksumAndSizesAreVerified) {
  msg::Weights w = MakeWeights(1, 2, 1000);
  EXPECT_TRUE(ValidateWeights(w).ok());
  w.blob()[17] ^= 1;
  EXPECT_EQ(ValidateWeights(w).message(), "weights checksum mismatch");
  EXPECT_EQ(ValidateWeights(w).code(), StatusCode::kInvalidArgument);
  w = MakeWeights(1, 2, 1000);
  w.num_elements(999);
  EXPECT_EQ(ValidateWeights(w).message(), "blob length does not match num_elements");
  w = MakeWeights(1, 2, 1000);
  w.schema_version(0);
  EXPECT_EQ(ValidateWeights(w).message(), "bad schema version");
  w = MakeWeights(1, 2, 1000);
  EXPECT_EQ(ValidateWeights(w, 100).message(), "weights blob too large");
}

// 2^62 float32 elements are 2^64 bytes: the product wraps to 0 bytes, an
// empty blob, and the receiver would allocate 2^62 floats.
TEST(WeightsValidation, AnElementCountWhoseByteSizeWrapsAroundIsRefused) {
  msg::Weights w = MakeWeights(1, 2, 0);
  ASSERT_TRUE(ValidateWeights(w).ok());
  w.num_elements(uint64_t{1} << 62);
  EXPECT_EQ(ValidateWeights(w).message(), "blob length does not match num_elements");
}

msg::Weights WithFirstParameter(msg::Weights w, const void* bits, size_t size) {
  std::memcpy(w.blob().data(), bits, size);
  w.checksum(Crc32(w.blob().data(), w.blob().size()));  // a correct checksum over bad values
  return w;
}

TEST(WeightsValidation, ANonFiniteParameterIsRefusedEvenWithACorrectChecksum) {
  const float nan = kNaN;
  const float infinity = std::numeric_limits<float>::infinity();
  EXPECT_EQ(ValidateWeights(WithFirstParameter(MakeWeights(1, 2, 10), &nan, 4)).message(), "non-finite parameter");
  EXPECT_EQ(ValidateWeights(WithFirstParameter(MakeWeights(1, 2, 10), &infinity, 4)).message(), "non-finite parameter");
  const float largest = std::numeric_limits<float>::max();
  EXPECT_TRUE(ValidateWeights(WithFirstParameter(MakeWeights(1, 2, 10), &largest, 4)).ok());

  msg::Weights half = MakeWeights(1, 2, 10);
  half.dtype(static_cast<uint8_t>(BlobDtype::kFloat16));
  half.blob().assign(40, 0);  // 20 zeros
  half.num_elements(20);
  const uint16_t half_infinity = 0x7C00, half_largest = 0x7BFF;
  EXPECT_TRUE(ValidateWeights(WithFirstParameter(half, &half_largest, 2)).ok());
  EXPECT_EQ(ValidateWeights(WithFirstParameter(half, &half_infinity, 2)).message(), "non-finite parameter");
}

TEST(ModelContractTest, ASequenceForAnotherModelIsRefusedWithWhatDiffers) {
  EXPECT_TRUE(CheckSequenceFitsModel(MakeSequence(1, 1), SampleModelContract()).ok());
  EXPECT_TRUE(CheckSequenceFitsModel(MakeSequence(1, 1), ModelContract{}).ok()) << "an empty contract checks nothing";
  testing::SequenceShape shape;
  shape.width = 20;
  EXPECT_EQ(CheckSequenceFitsModel(MakeSequence(1, 1, shape), SampleModelContract()).message(), "frame size not the model's");
  shape = {};
  shape.rgb = false;
  EXPECT_EQ(CheckSequenceFitsModel(MakeSequence(1, 1, shape), SampleModelContract()).message(), "no rgb frames for an rgb model");
  ModelContract depth_only = SampleModelContract();
  depth_only.rgb = false;
  EXPECT_TRUE(CheckSequenceFitsModel(MakeSequence(1, 1, shape), depth_only).ok());
  ModelContract c = SampleModelContract();
  c.history_frames = 2;
  EXPECT_EQ(CheckSequenceFitsModel(MakeSequence(1, 1), c).message(), "history frames not the model's frame stack");
  c = SampleModelContract();
  c.vector_dim = 12;
  EXPECT_EQ(CheckSequenceFitsModel(MakeSequence(1, 1), c).message(), "vector_dim not the model's");
  c = SampleModelContract();
  c.lstm_size = 32;
  EXPECT_EQ(CheckSequenceFitsModel(MakeSequence(1, 1), c).message(), "LSTM state size not the model's");
  c = SampleModelContract();
  c.max_steps = 7;
  EXPECT_EQ(CheckSequenceFitsModel(MakeSequence(1, 1), c).message(), "more steps than the learner's sequence length");
  c = SampleModelContract();
  c.num_actions = 1;
  msg::Sequence s = MakeSequence(1, 1);
  s.actions()[0] = 3;
  EXPECT_EQ(CheckSequenceFitsModel(s, c).message(), "action beyond the model's actions");
}

TEST(SamplingValidation, RequestsBatchesAndPriorityUpdates) {
  EXPECT_TRUE(ValidateSampleRequest(MakeSampleRequest(1, 1)).ok());
  auto request = MakeSampleRequest(1, 1);
  request.batch_size(0);
  EXPECT_EQ(ValidateSampleRequest(request).message(), "bad batch_size");

  EXPECT_TRUE(ValidateSampleBatch(MakeSampleBatch(1, 1)).ok());
  auto batch = MakeSampleBatch(1, 1);
  batch.probabilities()[0] = 0;
  EXPECT_EQ(ValidateSampleBatch(batch).message(), "probability outside (0, 1]");
  batch = MakeSampleBatch(1, 1);
  batch.sequences()[2].rewards()[0] = kNaN;
  EXPECT_EQ(ValidateSampleBatch(batch).message(), "sequence: NaN or infinite reward");
  batch = MakeSampleBatch(1, 1);
  batch.keys().pop_back();
  EXPECT_EQ(ValidateSampleBatch(batch).message(), "keys, probabilities, weights and sequences differ in length");

  EXPECT_TRUE(ValidatePriorityUpdate(MakePriorityUpdate(1, 1)).ok());
  auto update = MakePriorityUpdate(1, 1);
  update.priorities()[0] = std::nan("");
  EXPECT_EQ(ValidatePriorityUpdate(update).message(), "bad priority");
}

TEST(TelemetryValidation, EpisodeResults) {
  EXPECT_TRUE(ValidateEpisodeResult(MakeEpisodeResult(1, 1)).ok());
  auto result = MakeEpisodeResult(1, 1);
  result.termination(42);
  EXPECT_EQ(ValidateEpisodeResult(result).message(), "unknown termination");
}

// Episode results changed layout (target_hovered) while sequences did not:
// an earlier build's results are refused, its sequences still accepted.
TEST(TelemetryValidation, AnEarlierBuildsEpisodeResultIsRefusedButNotItsSequences) {
  auto result = MakeEpisodeResult(1, 1);
  result.schema_version(1);
  EXPECT_EQ(ValidateEpisodeResult(result).message(), "bad schema version");
  msg::Sequence sequence = MakeSequence(1, 1);
  ASSERT_EQ(sequence.schema_version(), 1u);
  EXPECT_TRUE(ValidateSequence(sequence).ok());
}

TEST(ExperienceAcksValidation, EachActorAtMostOnceAndABoundedCount) {
  EXPECT_TRUE(ValidateExperienceAcks(MakeExperienceAcks(1, 3)).ok());
  auto acks = MakeExperienceAcks(1, 3);
  acks.acks().push_back(acks.acks().front());
  EXPECT_EQ(ValidateExperienceAcks(acks).message(), "an actor acknowledged twice");
  acks.acks().clear();
  for (uint32_t actor = 0; actor <= kMaxAcknowledgedActors; ++actor) {
    msg::ActorAck ack;
    ack.actor_id(actor);
    acks.acks().push_back(ack);
  }
  EXPECT_EQ(ValidateExperienceAcks(acks).message(), "more actors than 1024");
  acks.acks().pop_back();
  EXPECT_TRUE(ValidateExperienceAcks(acks).ok());
}

TEST(LobbyValidation, InvitationsRequestsAndGrants) {
  EXPECT_TRUE(ValidateRunInvitation(MakeRunInvitation(1, 1)).ok());
  auto invitation = MakeRunInvitation(1, 1);
  invitation.run_id("run/../x");
  EXPECT_EQ(ValidateRunInvitation(invitation).message(), "bad run id");
  invitation = MakeRunInvitation(1, 1);
  invitation.config_yaml(std::string((1 << 20) + 1, 'a'));
  EXPECT_EQ(ValidateRunInvitation(invitation).message(), "config missing or over 1 MB");
  invitation = MakeRunInvitation(1, 1);
  invitation.free_slots(invitation.actor_slots() + 1);
  EXPECT_EQ(ValidateRunInvitation(invitation).message(), "actor slots out of range");

  EXPECT_TRUE(ValidateJoinRequest(MakeJoinRequest(1, 1)).ok());
  auto request = MakeJoinRequest(1, 1);
  request.count(257);
  EXPECT_EQ(ValidateJoinRequest(request).message(), "more than 256 actors asked");
  request = MakeJoinRequest(1, 1);
  request.host("");
  EXPECT_EQ(ValidateJoinRequest(request).message(), "bad host name");

  EXPECT_TRUE(ValidateJoinGrant(MakeJoinGrant(1, 1)).ok());
  auto grant = MakeJoinGrant(1, 1);
  grant.actor_ids().push_back(grant.num_actors());
  EXPECT_EQ(ValidateJoinGrant(grant).message(), "actor id beyond the ladder");
  grant = MakeJoinGrant(1, 1);
  grant.refusal("no free slot");
  EXPECT_EQ(ValidateJoinGrant(grant).message(), "neither actor ids nor a refusal, or both");
  grant.actor_ids().clear();
  EXPECT_TRUE(ValidateJoinGrant(grant).ok());
}

}  // namespace
}  // namespace trackgym
