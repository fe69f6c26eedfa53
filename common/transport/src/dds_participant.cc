#include "trackgym/common/dds_participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "trackgym/common/dds_profiles.h"
#include "trackgym/common/executable_dir.h"
#include "trackgym/common/fast_dds_log.h"
#include "trackgym/common/host_port.h"

namespace trackgym {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

constexpr const char* kProfilesName = "trackgym_profiles.xml";

// Discovery server "host:port" from the config or $ROS_DISCOVERY_SERVER.
std::string DiscoveryServerSetting(const TransportConfig& config) {
  if (!config.discovery_server.empty()) return config.discovery_server;
  const char* env = std::getenv("ROS_DISCOVERY_SERVER");
  return env ? env : "";
}

void ConfigureDiscovery(const TransportConfig& config, dds::DomainParticipantQos* qos) {
  auto& builtin = qos->wire_protocol().builtin;
  for (const auto& peer : config.initial_peers) {
    const auto ip = ResolveIpv4(peer);
    if (!ip) throw std::runtime_error("transport.initial_peers: cannot resolve '" + peer + "'");
    rtps::Locator_t locator;
    rtps::IPLocator::setIPv4(locator, *ip);
    builtin.initialPeersList.push_back(locator);
  }
  const std::string server = DiscoveryServerSetting(config);
  if (server.empty()) return;
  const auto host_port = ParseHostPort(server);
  if (!host_port) throw std::runtime_error("discovery server '" + server + "' is not host:port");
  const auto ip = ResolveIpv4(host_port->host);
  if (!ip) throw std::runtime_error("discovery server host '" + host_port->host + "' unknown");
  rtps::RemoteServerList_t servers;
  if (!eprosima::fastdds::rtps::load_environment_server_info(
          *ip + ":" + std::to_string(host_port->port), servers)) {
    throw std::runtime_error("Fast DDS refused discovery server '" + server + "'");
  }
  builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
  builtin.discovery_config.m_DiscoveryServers = servers;
}

void ConfigureTransports(const TransportConfig& config, dds::DomainParticipantQos* qos) {
  auto& transport = qos->transport();
  transport.use_builtin_transports = false;
  if (config.shared_memory) {
    auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    shm->segment_size(static_cast<uint32_t>(config.shm_segment_mb) << 20);
    transport.user_transports.push_back(shm);
  }
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->sendBufferSize = static_cast<uint32_t>(config.udp_buffer_kb) << 10;
  udp->receiveBufferSize = static_cast<uint32_t>(config.udp_buffer_kb) << 10;
  transport.user_transports.push_back(udp);
  transport.send_socket_buffer_size = udp->sendBufferSize;
  transport.listen_socket_buffer_size = udp->receiveBufferSize;
}

}  // namespace

std::string ResolveProfilesFile(const std::string& configured) {
  if (!configured.empty()) return configured;
  if (const char* env = std::getenv("TRACKGYM_DDS_PROFILES"); env && *env) return env;
  const auto installed = ExecutableDir() / ".." / "share" / "trackgym" / kProfilesName;
  if (std::filesystem::is_regular_file(installed)) return installed.lexically_normal().string();
  return std::string(TRACKGYM_SOURCE_DEPLOY_DIR) + "/dds/" + kProfilesName;
}

DdsParticipant::DdsParticipant(const TransportConfig& config, const std::string& name, SecurityRole role)
    : config_(config), profiles_file_(ResolveProfilesFile(config.profiles_file)) {
  RouteFastDdsLogToSpdlog();
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (!std::filesystem::is_regular_file(profiles_file_)) {
    throw std::runtime_error("DDS profiles file not found: " + profiles_file_);
  }
  LoadProfilesFile(profiles_file_);
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile("trackgym_participant", qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("profile 'trackgym_participant' missing in " + profiles_file_);
  }
  qos.name(name + "@" + std::to_string(getpid()));
  ConfigureTransports(config, &qos);
  ConfigureDiscovery(config, &qos);
  if (!config.security.dir.empty()) {
    for (const auto& [key, value] : SecurityProperties(config.security.dir, role)) {
      qos.properties().properties().emplace_back(key, value);
    }
  }

  participant_ = factory->create_participant(config.domain_id, qos);
  if (participant_ == nullptr) {
    throw std::runtime_error("cannot create DDS participant on domain " +
                             std::to_string(config.domain_id));
  }
  dds::PublisherQos publisher_qos = dds::PUBLISHER_QOS_DEFAULT;
  dds::SubscriberQos subscriber_qos = dds::SUBSCRIBER_QOS_DEFAULT;
  if (const std::string partition = RunPartition(config.run_id); !partition.empty()) {
    publisher_qos.partition().push_back(partition.c_str());
    subscriber_qos.partition().push_back(partition.c_str());
  }
  publisher_ = participant_->create_publisher(publisher_qos);
  subscriber_ = participant_->create_subscriber(subscriber_qos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw std::runtime_error("cannot create DDS publisher/subscriber");
  }
  spdlog::debug("DDS participant '{}' on domain {}, run '{}' (profiles {})", name, config.domain_id,
                config.run_id, profiles_file_);
}

DdsParticipant::~DdsParticipant() {
  if (participant_ == nullptr) return;
  if (participant_->delete_contained_entities() != ReturnCode_t::RETCODE_OK) {
    spdlog::warn("DDS: delete_contained_entities failed");
  }
  if (dds::DomainParticipantFactory::get_instance()->delete_participant(participant_) !=
      ReturnCode_t::RETCODE_OK) {
    spdlog::warn("DDS: delete_participant failed");
  }
}

dds::Topic* DdsParticipant::GetTopic(const std::string& name, dds::TypeSupport type) {
  std::lock_guard<std::mutex> lock(topics_mu_);
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot register DDS type " + type_name);
  }
  dds::Topic* topic = participant_->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create DDS topic " + name);
  topics_[name] = topic;
  return topic;
}

}  // namespace trackgym
