#include "trackgym/launcher/experiment_spec.h"

#include <filesystem>
#include <regex>
#include <set>

#include "trackgym/common/config_loader.h"

namespace trackgym::launcher {
namespace {

namespace fs = std::filesystem;

// Names become directory names: letters, digits, '_', '-', '.'.
bool IsName(const std::string& name) {
  static const std::regex kName(R"(^[A-Za-z0-9_][A-Za-z0-9_.-]*$)");
  return std::regex_match(name, kName);
}

std::string Indexed(const char* list, size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

// `file` as written in the spec at `spec_path`: from the spec's directory,
// else from the working directory.
std::string ResolvePath(const std::string& file, const std::string& spec_path, const std::string& key) {
  if (file.empty()) return file;
  const fs::path given(file);
  for (const fs::path& candidate : {fs::path(spec_path).parent_path() / given, given}) {
    if (given.is_absolute() && candidate != given) continue;
    if (fs::is_regular_file(candidate)) return fs::absolute(candidate).lexically_normal().string();
  }
  throw ConfigError(key, file, "no such file (looked beside the spec and in the working directory)", spec_path);
}

}  // namespace

void ExperimentMethod::Validate() const {
  ConfigCheck(IsName(name), "name", name, "must be a name of letters, digits, '_', '-' or '.'");
}

void ExperimentStage::Validate() const {
  ConfigCheck(IsName(name), "name", name, "must be a name of letters, digits, '_', '-' or '.'");
  ConfigCheck(!config.empty(), "config", config, "every stage needs a run config file");
  ConfigCheck(max_episodes >= 1, "max_episodes", std::to_string(max_episodes), "must be >= 1");
  for (size_t i = 0; i < marks.size(); ++i) {
    ConfigCheck(marks[i] >= 1, "marks", std::to_string(marks[i]), "episode counts must be >= 1");
    ConfigCheck(i == 0 || marks[i] > marks[i - 1], "marks", std::to_string(marks[i]), "must be ascending");
    ConfigCheck(marks[i] <= max_episodes, "marks", std::to_string(marks[i]),
                "is above max_episodes (" + std::to_string(max_episodes) + "): the stage ends before it");
  }
}

std::vector<int64_t> ExperimentStage::EvaluatedMarks() const {
  std::vector<int64_t> out = marks;
  if (out.empty() || out.back() != max_episodes) out.push_back(max_episodes);
  return out;
}

void ExperimentEvaluation::Validate() const {
  ConfigCheck(episodes >= 1 && episodes <= 100000, "episodes", std::to_string(episodes), "must be in [1, 100000]");
  ConfigCheck(level >= -1, "level", std::to_string(level), "must be >= 0, or -1 for each run's evaluation level");
}

void ExperimentSpec::Validate() const {
  ConfigCheck(!seeds.empty(), "seeds", "[]", "needs at least one seed");
  ConfigCheck(std::set<uint64_t>(seeds.begin(), seeds.end()).size() == seeds.size(), "seeds", "",
              "seeds must differ");
  ConfigCheck(actors >= 0 && actors <= 256, "actors", std::to_string(actors), "must be in [0, 256]");
  ConfigCheck(parallel >= 1 && parallel <= 64, "parallel", std::to_string(parallel), "must be in [1, 64]");
  ConfigCheck(smoothing >= 1, "smoothing", std::to_string(smoothing), "must be >= 1");
  ConfigCheck(!methods.empty(), "methods", "[]", "needs at least one method");
  ConfigCheck(!stages.empty(), "stages", "[]", "needs at least one stage");
  std::set<std::string> names;
  for (size_t i = 0; i < methods.size(); ++i) {
    ValidateSection(Indexed("methods", i), methods[i]);
    ConfigCheck(names.insert(methods[i].name).second, Indexed("methods", i) + ".name", methods[i].name,
                "two methods have this name");
  }
  names.clear();
  for (size_t i = 0; i < stages.size(); ++i) {
    ValidateSection(Indexed("stages", i), stages[i]);
    const std::string& from = stages[i].init_from;
    ConfigCheck(from.empty() || names.count(from) == 1, Indexed("stages", i) + ".init_from", from,
                "names no earlier stage: a stage can only start from the weights of one run before it");
    ConfigCheck(names.insert(stages[i].name).second, Indexed("stages", i) + ".name", stages[i].name,
                "two stages have this name");
  }
  ValidateSection("evaluation", evaluation);
}

ExperimentSpec LoadExperimentSpec(const std::string& path) {
  ExperimentSpec spec = LoadConfig<ExperimentSpec>(path);
  for (size_t i = 0; i < spec.methods.size(); ++i) {
    spec.methods[i].config = ResolvePath(spec.methods[i].config, path, Indexed("methods", i) + ".config");
  }
  for (size_t i = 0; i < spec.stages.size(); ++i) {
    spec.stages[i].config = ResolvePath(spec.stages[i].config, path, Indexed("stages", i) + ".config");
  }
  for (const ExperimentMethod& method : spec.methods) {
    for (const ExperimentStage& stage : spec.stages) {
      try {
        (void)ExperimentRunConfig(spec, method, stage, spec.seeds.front(),
                                  stage.init_from.empty() ? "" : "checkpoint-of-" + stage.init_from);
      } catch (const ConfigError& e) {
        throw ConfigError(e.key(), e.value(),
                          e.reason() + " (method " + method.name + ", stage " + stage.name + ", from " +
                              e.source() + ")",
                          path);
      }
    }
  }
  return spec;
}

run::RunConfig ExperimentRunConfig(const ExperimentSpec& spec, const ExperimentMethod& method,
                                   const ExperimentStage& stage, uint64_t seed, const std::string& init_from) {
  run::RunConfig config;
  ApplyConfigFile(stage.config, &config);
  if (!method.config.empty()) ApplyConfigFile(method.config, &config);
  // The method's set comes last: a row is defined by its algorithm and reward, so a row like
  // Paper_Reward keeps its reward in a stage that changes the reward of every other row.
  ApplyOverrides(stage.set, &config);
  ApplyOverrides(method.set, &config);
  config.actor.seed = config.learner.seed = config.replay.table.seed = seed;
  config.training.max_episodes = stage.max_episodes;
  config.training.checkpoint_at_episodes = stage.EvaluatedMarks();
  config.training.init_from = init_from;
  if (spec.evaluation.level >= 0) config.training.evaluation.level = spec.evaluation.level;
  config.DeriveDefaults();
  try {
    config.Validate();
  } catch (const ConfigError& e) {
    throw e.WithSource("the run config of method " + method.name + ", stage " + stage.name);
  }
  return config;
}

}  // namespace trackgym::launcher
