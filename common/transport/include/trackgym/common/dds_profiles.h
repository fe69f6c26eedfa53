#pragma once
// Named profiles of a Fast DDS XML profiles file (deploy/dds/trackgym_profiles.xml).

#include <string>

namespace trackgym {

// The participant profile the Fast DDS discovery server of
// `trackgym train --listen` runs with (fast-discovery-server -x NAME@FILE).
inline constexpr const char* kDiscoveryServerProfile = "discovery_server";

// Whether `profiles_file` defines a participant profile named `profile`.
// Loads the file into Fast DDS's factory (harmless when already loaded);
// throws std::runtime_error when Fast DDS cannot load it. Any thread.
bool DefinesParticipantProfile(const std::string& profiles_file, const std::string& profile);

}  // namespace trackgym
