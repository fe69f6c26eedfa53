#include "trackgym/replay/experience_log_player.h"

#include <utility>

#include "trackgym/common/config_error.h"
#include "trackgym/common/topics.h"

namespace trackgym::replay {

using namespace std::chrono_literals;

void PlayConfig::Validate() const {
  ValidateSection("transport", transport);
  ValidateSection("logging", logging);
}

ExperienceLogPlayer::ExperienceLogPlayer(std::shared_ptr<DdsParticipant> participant, PlayOptions options)
    : participant_(std::move(participant)), writer_(participant_), options_(std::move(options)) {}

Status ExperienceLogPlayer::Play(PlayReport* report) {
  if (options_.readers > 0 && !writer_.WaitForReaders(static_cast<size_t>(options_.readers), 60s).ok()) {
    return Status::Timeout("no reader of " + std::string(topics::kExperience.name) + " appeared within 60 s");
  }
  const auto start = std::chrono::steady_clock::now();
  Status publish_error;
  const Status read = ReadExperienceLog(
      options_.log_dir,
      [&](msg::Sequence&& sequence) {
        if (options_.rate > 0) {
          const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                       std::chrono::duration<double>(static_cast<double>(report->sent) / options_.rate));
          if (stop_.WaitFor(due - std::chrono::steady_clock::now())) return false;
        }
        while (!stop_.stopped()) {
          const Status w = writer_.Publish(sequence, 1000ms);
          if (w.ok()) {
            ++report->sent;
            return true;
          }
          if (w.code() != StatusCode::kTimeout) {
            publish_error = w;
            return false;
          }
        }
        return false;
      },
      &report->log);
  if (!read.ok()) return read;
  if (!publish_error.ok()) return publish_error;
  if (!stop_.stopped()) (void)writer_.WaitForAcknowledgments(30s);
  report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status::Ok();
}

}  // namespace trackgym::replay
