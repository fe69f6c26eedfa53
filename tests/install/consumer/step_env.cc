// Steps the installed TrackGym environment with the installed basic preset's
// env section and the scripted pursuit; prints how the episode ended.
#include <yaml-cpp/yaml.h>

#include <cstdio>

#include "trackgym/common/config_loader.h"
#include "trackgym/sim/drone_env.h"
#include "trackgym/sim/scripted_pursuit.h"

int main() {
  // The env section of the whole-run preset; the other sections are not this program's.
  const char* preset = TRACKGYM_PRESETS_DIR "/basic.yaml";
  const auto env_config =
      trackgym::LoadConfigFromYaml<trackgym::sim::EnvConfig>(YAML::LoadFile(preset)["env"], preset);
  trackgym::sim::DroneEnv env(env_config);
  env.Reset(1);
  trackgym::sim::StepResult r;
  do {
    r = env.Step(trackgym::sim::ScriptedPursuitAction(env));
  } while (!r.terminated && !r.truncated);
  std::printf("%s after %d steps\n", trackgym::TerminationName(r.info.termination), r.info.step);
  return 0;
}
