#pragma once
// Presets by name, from wherever TrackGym runs: `--config basic`,
// `--env complex`. Pure file look-ups; thread-safe.

#include <string>

namespace trackgym::run {

// A path (it holds a '/' or ends in .yaml) is returned as it is. A name is
// looked up as configs/NAME.yaml under the current directory, then in the
// installed presets (<executable>/../share/trackgym/configs), then in this
// source tree's configs/. Throws ConfigError naming `flag` and every place
// looked in when a name is found nowhere.
std::string ResolvePreset(const std::string& name_or_path, const std::string& flag);

}  // namespace trackgym::run
