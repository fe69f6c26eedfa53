#include "trackgym/actor/actor_config.h"

#include "trackgym/common/config_error.h"

namespace trackgym::actor {

void ActorConfig::Validate() const {
  ConfigCheck(sequence_length >= 2 && sequence_length <= 1024, "sequence_length",
              std::to_string(sequence_length), "must be in [2, 1024]");
  ConfigCheck(sequence_period >= 1 && sequence_period <= sequence_length, "sequence_period",
              std::to_string(sequence_period), "must be in [1, sequence_length]");
  ConfigCheck(epsilon_schedule == "apex" || epsilon_schedule == "linear" || epsilon_schedule == "fixed",
              "epsilon_schedule", epsilon_schedule, "must be one of apex, linear, fixed");
  ConfigCheck(apex_base > 0 && apex_base <= 1, "apex_base", std::to_string(apex_base), "must be in (0, 1]");
  ConfigCheck(apex_alpha >= 0, "apex_alpha", std::to_string(apex_alpha), "must be >= 0");
  ConfigCheck(epsilon_start >= 0 && epsilon_start <= 1, "epsilon_start", std::to_string(epsilon_start),
              "must be in [0, 1]");
  ConfigCheck(epsilon_end >= 0 && epsilon_end <= 1, "epsilon_end", std::to_string(epsilon_end),
              "must be in [0, 1]");
  ConfigCheck(epsilon_decay_steps >= 1, "epsilon_decay_steps", std::to_string(epsilon_decay_steps),
              "must be >= 1");
  ConfigCheck(exploration_max_duration >= 1 && exploration_max_duration <= 10000, "exploration_max_duration",
              std::to_string(exploration_max_duration), "must be in [1, 10000]");
  ConfigCheck(exploration_duration_exponent > 0, "exploration_duration_exponent",
              std::to_string(exploration_duration_exponent), "must be > 0");
  ConfigCheck(wait_for_weights_s >= 0, "wait_for_weights_s", std::to_string(wait_for_weights_s), "must be >= 0");
  ConfigCheck(status_period_s > 0, "status_period_s", std::to_string(status_period_s), "must be > 0");
  ConfigCheck(lower_level_share >= 0 && lower_level_share <= 1, "lower_level_share",
              std::to_string(lower_level_share), "must be in [0, 1]");
  ConfigCheck(hovering_target_share >= 0 && hovering_target_share <= 1, "hovering_target_share",
              std::to_string(hovering_target_share), "must be in [0, 1]");
  ConfigCheck(zstd_level >= 1 && zstd_level <= 19, "zstd_level", std::to_string(zstd_level), "must be in [1, 19]");
}

}  // namespace trackgym::actor
