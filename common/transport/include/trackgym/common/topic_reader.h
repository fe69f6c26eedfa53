#pragma once
// TopicReader<Message>: receives one TrackGym topic into a bounded queue.
//
// The DDS listener only takes samples and hands them to the queue; it never
// blocks. When the queue is full, samples stay in the DDS reader's history,
// whose resource limits then push back on reliable writers: nothing is lost
// and memory stays bounded. Take() refills the queue from the history.
//
// Every sample is decoded by a guarded decoder (guarded_pub_sub_type.h) and
// then passes `validator`; one that does not decode, or that the validator
// rejects, is counted by reason, logged (rate-limited) and dropped. Samples
// without valid data (dispose / unregister notifications) are skipped.
//
// Take() may be called from any thread; the listener runs on a DDS thread.

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "trackgym/common/bounded_queue.h"
#include "trackgym/common/dds_participant.h"
#include "trackgym/common/poll_until.h"
#include "trackgym/common/status.h"
#include "trackgym/common/topics.h"

namespace trackgym {

// Ok for a valid message, else a status whose message is the reason it is not.
template <typename Message>
using MessageValidator = std::function<Status(const Message&)>;

struct ReaderCounters {
  uint64_t accepted = 0;
  uint64_t rejected = 0;
  std::map<std::string, uint64_t> rejected_by_reason;
};

template <typename Message>
class TopicReader {
 public:
  // Throws std::runtime_error when the profile or the reader cannot be made.
  TopicReader(std::shared_ptr<DdsParticipant> participant, const TopicSpec& spec,
              MessageValidator<Message> validator, size_t queue_capacity = 16)
      : participant_(std::move(participant)),
        topic_name_(spec.name),
        validator_(std::move(validator)),
        queue_(queue_capacity),
        listener_(this) {
    namespace dds = eprosima::fastdds::dds;
    dds::Topic* topic = participant_->GetTopic(
        spec.name, dds::TypeSupport(new typename MessageTraits<Message>::PubSubType()));
    dds::DataReaderQos qos;
    if (participant_->subscriber()->get_datareader_qos_from_profile(spec.reader_profile, qos) !=
        ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(std::string("DDS profile '") + spec.reader_profile +
                               "' missing in " + participant_->profiles_file());
    }
    qos.data_sharing().off();
    // The listener only once reader_ is set: a writer in this process can
    // deliver (TRANSIENT_LOCAL data, intraprocess) on its own thread before
    // create_datareader returns. What arrived before is drained here.
    reader_ = participant_->subscriber()->create_datareader(topic, qos, nullptr,
                                                            eprosima::fastdds::dds::StatusMask::none());
    if (reader_ == nullptr) {
      throw std::runtime_error(std::string("cannot create DDS reader for ") + spec.name);
    }
    reader_->set_listener(&listener_, eprosima::fastdds::dds::StatusMask::data_available());
    Drain();
  }

  ~TopicReader() {
    queue_.Close();
    {
      std::lock_guard<std::mutex> lock(drain_mu_);
      closing_ = true;
    }
    reader_->set_listener(nullptr);
    participant_->subscriber()->delete_datareader(reader_);
  }
  TopicReader(const TopicReader&) = delete;
  TopicReader& operator=(const TopicReader&) = delete;

  // Blocks up to `timeout` for the next valid message (kOk), or returns
  // kTimeout, or kUnavailable after Close().
  Status Take(std::chrono::nanoseconds timeout, Message* out) {
    Status status = queue_.Pop(timeout, out);
    if (status.ok()) Drain();
    return status;
  }

  // Wakes every Take() waiter; later Take() calls return kUnavailable once empty.
  void Close() { queue_.Close(); }

  size_t matched_writers() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return static_cast<size_t>(status.current_count);
  }

  Status WaitForWriters(size_t count, std::chrono::milliseconds timeout) const {
    if (PollUntil([&] { return matched_writers() >= count; }, timeout)) return Status::Ok();
    return Status::Timeout(topic_name_ + ": " + std::to_string(matched_writers()) + " of " +
                           std::to_string(count) + " writers matched");
  }

  ReaderCounters counters() const {
    std::lock_guard<std::mutex> lock(counters_mu_);
    return counters_;
  }

 private:
  class Listener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit Listener(TopicReader* owner) : owner_(owner) {}
    void on_data_available(eprosima::fastdds::dds::DataReader*) override { owner_->Drain(); }

   private:
    TopicReader* owner_;
  };

  // Moves samples from the DDS history into the queue while it has room.
  //
  // Called from the listener (a DDS thread that may hold the reader's
  // internal lock) and from Take(). Blocking on drain_mu_ here could deadlock
  // against a Take() that holds it while waiting inside take_next_sample, so
  // a caller that cannot get the lock only flags pending_ and the holder
  // drains again before it leaves.
  void Drain() {
    pending_.store(true);
    while (pending_.load() && drain_mu_.try_lock()) {
      pending_.store(false);
      if (!closing_) TakeWhileRoom();
      drain_mu_.unlock();
    }
  }

  void TakeWhileRoom() {
    while (!queue_.full()) {
      Message message;
      eprosima::fastdds::dds::SampleInfo info;
      (void)TakeDecodeFailures();  // ones left by a decode outside this reader
      const ReturnCode_t taken = reader_->take_next_sample(&message, &info);
      // Fast DDS removes each sample that does not decode and goes on to the
      // next in the same take: one take can drop several and still return a
      // good sample.
      const std::vector<std::string> failures = TakeDecodeFailures();
      for (const std::string& failure : failures) Reject("undecodable: " + failure);
      if (taken != ReturnCode_t::RETCODE_OK) {
        if (failures.empty()) return;
        continue;
      }
      if (!info.valid_data) continue;  // dispose / unregister notifications
      if (Status valid = validator_ ? validator_(message) : Status::Ok(); !valid.ok()) {
        Reject(valid.message());
        continue;
      }
      {
        std::lock_guard<std::mutex> counters_lock(counters_mu_);
        ++counters_.accepted;
      }
      if (!queue_.TryPush(std::move(message))) return;  // closed: shutting down
    }
  }

  void Reject(const std::string& reason) {
    uint64_t count;
    {
      std::lock_guard<std::mutex> lock(counters_mu_);
      ++counters_.rejected;
      count = ++counters_.rejected_by_reason[reason];
    }
    if (count <= 10 || count % 1000 == 0) {
      spdlog::warn("{}: dropped invalid sample ({}), {} so far for this reason", topic_name_,
                   reason, count);
    }
  }

  std::shared_ptr<DdsParticipant> participant_;
  std::string topic_name_;
  MessageValidator<Message> validator_;
  BoundedQueue<Message> queue_;
  Listener listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::mutex drain_mu_;
  std::atomic<bool> pending_{false};
  bool closing_ = false;  // guarded by drain_mu_
  mutable std::mutex counters_mu_;
  ReaderCounters counters_;
};

}  // namespace trackgym
