#pragma once
// TopicWriter<Message>: publishes one TrackGym topic.
//
// QoS comes from the topic's XML writer profile; data-sharing is forced off
// (in Fast DDS 2.9 it can spin forever at exit and lose samples silently).
// TrackGym's profiles are all KEEP_LAST (topics.h): Write() then replaces the
// oldest sample of a full history and never waits for readers. Under a
// KEEP_ALL profile it blocks while reliable readers have no room, retries the
// early TIMEOUTs Fast DDS returns under load, and gives up with kTimeout
// after the configured write timeout. Any thread may call Write().

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "trackgym/common/dds_participant.h"
#include "trackgym/common/poll_until.h"
#include "trackgym/common/status.h"
#include "trackgym/common/topics.h"

namespace trackgym {

template <typename Message>
class TopicWriter {
 public:
  // Throws std::runtime_error when the profile or the writer cannot be made.
  TopicWriter(std::shared_ptr<DdsParticipant> participant, const TopicSpec& spec)
      : participant_(std::move(participant)), topic_name_(spec.name) {
    namespace dds = eprosima::fastdds::dds;
    dds::Topic* topic = participant_->GetTopic(
        spec.name, dds::TypeSupport(new typename MessageTraits<Message>::PubSubType()));
    dds::DataWriterQos qos;
    if (participant_->publisher()->get_datawriter_qos_from_profile(spec.writer_profile, qos) !=
        ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(std::string("DDS profile '") + spec.writer_profile +
                               "' missing in " + participant_->profiles_file());
    }
    qos.data_sharing().off();
    writer_ = participant_->publisher()->create_datawriter(topic, qos);
    if (writer_ == nullptr) {
      throw std::runtime_error(std::string("cannot create DDS writer for ") + spec.name);
    }
  }

  ~TopicWriter() { participant_->publisher()->delete_datawriter(writer_); }
  TopicWriter(const TopicWriter&) = delete;
  TopicWriter& operator=(const TopicWriter&) = delete;

  Status Write(const Message& message) {
    return Write(message, std::chrono::duration_cast<std::chrono::milliseconds>(
                              std::chrono::duration<double>(participant_->config().write_timeout_s)));
  }

  Status Write(const Message& message, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    auto* data = const_cast<Message*>(&message);  // DDS API takes void*; it only reads
    while (true) {
      const ReturnCode_t rc = writer_->write(data, eprosima::fastdds::dds::HANDLE_NIL);
      if (rc == ReturnCode_t::RETCODE_OK) return Status::Ok();
      if (rc != ReturnCode_t::RETCODE_TIMEOUT && rc != ReturnCode_t::RETCODE_OUT_OF_RESOURCES) {
        return Status::Internal("DDS write on " + topic_name_ + " failed, code " +
                                std::to_string(rc()));
      }
      if (std::chrono::steady_clock::now() >= deadline) {
        return Status::Timeout("DDS write on " + topic_name_ + ": readers gave no room in time");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  // The history depth of a KEEP_LAST writer (samples kept for late
  // acknowledgements); 0 for KEEP_ALL.
  int keep_last_depth() const {
    const eprosima::fastdds::dds::DataWriterQos qos = writer_->get_qos();
    return qos.history().kind == eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS ? qos.history().depth : 0;
  }

  size_t matched_readers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return static_cast<size_t>(status.current_count);
  }

  // Blocks until at least `count` readers matched (kOk) or the timeout (kTimeout).
  Status WaitForReaders(size_t count, std::chrono::milliseconds timeout) const {
    if (PollUntil([&] { return matched_readers() >= count; }, timeout)) return Status::Ok();
    return Status::Timeout(topic_name_ + ": " + std::to_string(matched_readers()) + " of " +
                           std::to_string(count) + " readers matched");
  }

  // Blocks until every matched reliable reader acknowledged what was written.
  Status WaitForAcknowledgments(std::chrono::milliseconds timeout) const {
    const auto ms = timeout.count();
    const eprosima::fastrtps::Duration_t max_wait(static_cast<int32_t>(ms / 1000),
                                                 static_cast<uint32_t>((ms % 1000) * 1000000));
    return writer_->wait_for_acknowledgments(max_wait) == ReturnCode_t::RETCODE_OK
               ? Status::Ok()
               : Status::Timeout(topic_name_ + ": samples not acknowledged in time");
  }

 private:
  std::shared_ptr<DdsParticipant> participant_;
  std::string topic_name_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace trackgym
