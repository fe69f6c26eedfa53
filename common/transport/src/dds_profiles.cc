#include "trackgym/common/dds_profiles.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <stdexcept>

namespace trackgym {

namespace dds = eprosima::fastdds::dds;

void LoadProfilesFile(const std::string& profiles_file) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(profiles_file) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("Fast DDS could not load profiles from " + profiles_file);
  }
}

bool DefinesParticipantProfile(const std::string& profiles_file, const std::string& profile) {
  LoadProfilesFile(profiles_file);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  return factory->get_participant_qos_from_profile(profile, qos) == ReturnCode_t::RETCODE_OK;
}

}  // namespace trackgym
