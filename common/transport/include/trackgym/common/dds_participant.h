#pragma once
// DdsParticipant: one process's membership in the TrackGym DDS domain.
//
// Loads the XML QoS profiles, sets up transports (shared memory with a large
// segment, UDPv4 with large socket buffers), discovery (multicast, initial
// peers or a discovery server) and owns one DDS Publisher and Subscriber.
// Construction throws std::runtime_error with the reason when DDS refuses.
// Destruction deletes every contained entity; TopicWriter / TopicReader hold
// a shared_ptr to it so it always outlives them.
//
// Thread-safe: writers and readers may be created from any thread.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "trackgym/common/security_files.h"
#include "trackgym/common/transport_config.h"

namespace trackgym {

// Where the XML profiles are: config value, else $TRACKGYM_DDS_PROFILES, else
// the installed copy next to the executable, else the source tree's copy.
std::string ResolveProfilesFile(const std::string& configured);

class DdsParticipant {
 public:
  // `role`: whose identity and permissions it uses when
  // config.security.dir is set (ignored otherwise).
  DdsParticipant(const TransportConfig& config, const std::string& name, SecurityRole role = SecurityRole::kTools);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  const TransportConfig& config() const { return config_; }
  const std::string& profiles_file() const { return profiles_file_; }

  // Registers `type` (once per type name) and returns the topic `name`,
  // creating it on first use. Throws std::runtime_error on failure.
  eprosima::fastdds::dds::Topic* GetTopic(const std::string& name,
                                          eprosima::fastdds::dds::TypeSupport type);

 private:
  TransportConfig config_;
  std::string profiles_file_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex topics_mu_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace trackgym
