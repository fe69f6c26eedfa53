#pragma once
// Named profiles of a Fast DDS XML profiles file (deploy/dds/trackgym_profiles.xml).

#include <string>

namespace trackgym {

// The participant profile the Fast DDS discovery server of
// `trackgym train --listen` runs with (fast-discovery-server -x NAME@FILE).
inline constexpr const char* kDiscoveryServerProfile = "discovery_server";

// Loads `profiles_file` into Fast DDS's participant factory; loading the same
// file twice in one process is harmless. Throws std::runtime_error when Fast
// DDS cannot load it. Any thread.
void LoadProfilesFile(const std::string& profiles_file);

// Whether `profiles_file` defines a participant profile named `profile`.
// Loads the file first (LoadProfilesFile, which may throw). Any thread.
bool DefinesParticipantProfile(const std::string& profiles_file, const std::string& profile);

}  // namespace trackgym
