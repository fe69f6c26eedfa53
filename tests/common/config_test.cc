#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "child_process.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/replay/experience_log_player.h"
#include "trackgym/run/run_config.h"

namespace trackgym {
namespace {

using testing::TempDir;

// Every supported field type, nested, with defaults.
struct Inner {
  double gain = 0.25;
  std::vector<int> sizes{32, 64};
  template <typename A>
  void Serialize(A* a) {
    a->Visit("gain", &gain);
    a->Visit("sizes", &sizes);
  }
  void Validate() const { ConfigCheck(gain > 0, "gain", std::to_string(gain), "must be > 0"); }
};

struct Outer {
  bool enabled = true;
  int count = 3;
  uint64_t big = 1ull << 40;
  float ratio = 0.1f;
  std::string name = "basic";
  std::vector<std::string> tags{"a", "b"};
  Inner inner;
  template <typename A>
  void Serialize(A* a) {
    a->Visit("enabled", &enabled);
    a->Visit("count", &count);
    a->Visit("big", &big);
    a->Visit("ratio", &ratio);
    a->Visit("name", &name);
    a->Visit("tags", &tags);
    a->Visit("inner", &inner);
  }
  void Validate() const { ValidateSection("inner", inner); }
};

class ConfigTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    const std::string path = dir_.path() + "/config" + std::to_string(files_++) + ".yaml";
    std::ofstream(path) << text;
    return path;
  }

  // Loads `text` as run::RunConfig and returns the error it must raise.
  ConfigError LoadError(const std::string& text, const std::vector<std::string>& overrides = {}) {
    const std::string path = Write(text);
    try {
      LoadConfig<run::RunConfig>(path, overrides);
    } catch (const ConfigError& e) {
      return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return ConfigError("", "", "");
  }

  TempDir dir_;
  int files_ = 0;
};

TEST_F(ConfigTest, EmptyFileGivesDefaults) {
  const auto config = LoadConfig<run::RunConfig>(Write(""));
  EXPECT_EQ(config.transport.domain_id, 0);
  EXPECT_EQ(config.transport.shm_segment_mb, 32);
  EXPECT_EQ(config.logging.level, "info");
}

TEST_F(ConfigTest, FileValuesOverrideDefaultsAndTheRestStay) {
  const auto config = LoadConfig<run::RunConfig>(
      Write("transport:\n  domain_id: 42\n  initial_peers: [10.0.0.2, hostb]\n"));
  EXPECT_EQ(config.transport.domain_id, 42);
  EXPECT_EQ(config.transport.initial_peers, (std::vector<std::string>{"10.0.0.2", "hostb"}));
  EXPECT_EQ(config.transport.udp_buffer_kb, 4096);
}

TEST_F(ConfigTest, WriteThenReadGivesEqualConfig) {
  Outer original;
  original.enabled = false;
  original.count = -17;
  original.big = 123456789012345ull;
  original.ratio = 0.3f;
  original.name = "with: colon and 'quotes'";
  original.tags = {};
  original.inner.gain = 1.0 / 3.0;
  original.inner.sizes = {1, 2, 3};
  const std::string yaml = ConfigToYaml(original);
  const Outer loaded = LoadConfigFromYaml<Outer>(YAML::Load(yaml), "round trip");
  EXPECT_EQ(loaded.enabled, original.enabled);
  EXPECT_EQ(loaded.count, original.count);
  EXPECT_EQ(loaded.big, original.big);
  EXPECT_EQ(loaded.ratio, original.ratio);
  EXPECT_EQ(loaded.name, original.name);
  EXPECT_EQ(loaded.tags, original.tags);
  EXPECT_EQ(loaded.inner.gain, original.inner.gain);  // bit-exact: 17 significant digits
  EXPECT_EQ(loaded.inner.sizes, original.inner.sizes);
  EXPECT_EQ(ConfigToYaml(loaded), yaml);
}

TEST_F(ConfigTest, WrittenDefaultsOfTheRealConfigLoadBack) {
  const run::RunConfig defaults;
  const std::string path = Write(ConfigToYaml(defaults));
  EXPECT_EQ(ConfigToYaml(LoadConfig<run::RunConfig>(path)), ConfigToYaml(defaults));
}

TEST_F(ConfigTest, ShippedPresetsLoad) {
  const std::string configs = std::string(TRACKGYM_SOURCE_DIR) + "/configs/";
  const auto basic = LoadConfig<run::RunConfig>(configs + "basic.yaml");
  for (const char* name : {"basic", "complex", "complex_indoor"}) {
    const auto config = LoadConfig<run::RunConfig>(configs + name + ".yaml");
    EXPECT_EQ(config.env.scene.kind, name == std::string("basic") ? "basic" : "complex") << name;
    // One network and one way of learning, so that basic weights transfer as they are.
    EXPECT_EQ(ConfigToYaml(config.model), ConfigToYaml(basic.model)) << name;
    EXPECT_EQ(ConfigToYaml(config.learner), ConfigToYaml(basic.learner)) << name;
  }
  EXPECT_EQ(LoadConfig<run::RunConfig>(configs + "complex_indoor.yaml").env.scene.variant, "indoor");
  // The presets read the range rate, and their model section alone (as a program acting without a run config
  // reads it) builds the network that fits.
  EXPECT_TRUE(basic.env.observation.range_rate);
  const auto model_alone = LoadConfigFromYaml<policy::ModelConfig>(YAML::LoadFile(configs + "basic.yaml")["model"],
                                                                   "basic.yaml");
  EXPECT_EQ(ConfigToYaml(model_alone), ConfigToYaml(basic.model));
}

TEST_F(ConfigTest, APresetChangesOnlyWhatItNamesOfItsBase) {
  const std::string base = Write("transport:\n  domain_id: 4\n  udp_buffer_kb: 512\nlogging:\n  level: debug\n");
  const std::string name = std::filesystem::path(base).filename().string();
  const std::string middle = Write("base: " + name + "\ntransport:\n  domain_id: 5\n");
  const auto config =
      LoadConfig<run::RunConfig>(Write("base: " + std::filesystem::path(middle).filename().string() +
                                       "\nlogging:\n  level: warn\n"));
  EXPECT_EQ(config.transport.domain_id, 5);
  EXPECT_EQ(config.transport.udp_buffer_kb, 512);
  EXPECT_EQ(config.logging.level, "warn");

  const std::string bad_base = Write("transport:\n  domian_id: 1\n");
  const ConfigError in_base = LoadError("base: " + std::filesystem::path(bad_base).filename().string());
  EXPECT_EQ(in_base.key(), "transport.domian_id");
  EXPECT_EQ(in_base.source(), bad_base) << "names the base file, not the preset";
  const std::string self = dir_.path() + "/config" + std::to_string(files_) + ".yaml";
  EXPECT_NE(LoadError("base: " + std::filesystem::path(self).filename().string()).reason().find("cycle"),
            std::string::npos);
  EXPECT_NE(LoadError("base: absent.yaml").reason().find("not found"), std::string::npos);
}

// trackgym-play reads the transport and logging sections of a run config.
TEST_F(ConfigTest, AToolReadsItsSectionsOfARunConfigAndItsBasesIgnoringTheRest) {
  const std::string base = Write("transport:\n  domain_id: 4\n  udp_buffer_kb: 512\nlearner:\n  batch_size: 8\n");
  const std::string preset = Write("base: " + std::filesystem::path(base).filename().string() +
                                   "\ntransport:\n  domain_id: 5\nenv:\n  max_steps: 50\n");
  const auto config = LoadConfigSections<replay::PlayConfig>(preset, {"transport", "logging"}, {"logging.level=warn"});
  EXPECT_EQ(config.transport.domain_id, 5);
  EXPECT_EQ(config.transport.udp_buffer_kb, 512) << "from the base";
  EXPECT_EQ(config.logging.level, "warn");
  EXPECT_EQ(LoadConfigSections<replay::PlayConfig>("", {"transport"}).transport.domain_id, TransportConfig{}.domain_id);
  try {
    LoadConfigSections<replay::PlayConfig>(Write("transport:\n  domian_id: 3\n"), {"transport"});
    ADD_FAILURE() << "a bad key in a section the tool reads is still an error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "transport.domian_id");
  }
}

TEST_F(ConfigTest, UnknownKeyNamesKeyAndFile) {
  const ConfigError e = LoadError("transport:\n  domian_id: 3\n");
  EXPECT_EQ(e.key(), "transport.domian_id");
  EXPECT_EQ(e.value(), "3");
  EXPECT_NE(e.source().find(".yaml"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("domain_id"), std::string::npos) << "lists the known keys";
}

// Found by fuzz_config: a YAML key that is a map escaped as a yaml-cpp
// conversion error instead of naming the section it is in.
TEST_F(ConfigTest, AKeyThatIsAMapIsAConfigErrorNamingItsSection) {
  const ConfigError e = LoadError("env:\n  ? {physics: 1}\n  : 2\n");
  EXPECT_EQ(e.key(), "env.?");
  EXPECT_NE(std::string(e.what()).find("plain name"), std::string::npos) << e.what();
}

TEST_F(ConfigTest, UnknownTopLevelSection) {
  EXPECT_EQ(LoadError("transprot:\n  domain_id: 3\n").key(), "transprot");
}

TEST_F(ConfigTest, WrongTypeNamesKeyAndValue) {
  const ConfigError e = LoadError("transport:\n  domain_id: abc\n");
  EXPECT_EQ(e.key(), "transport.domain_id");
  EXPECT_EQ(e.value(), "abc");
  EXPECT_EQ(e.reason(), "expected an integer");
  EXPECT_EQ(LoadError("transport:\n  shared_memory: maybe\n").reason(), "expected true or false");
  EXPECT_EQ(LoadError("transport:\n  write_timeout_s: soon\n").reason(), "expected a number");
  EXPECT_EQ(LoadError("transport:\n  initial_peers: hostb\n").reason(), "expected a list");
  EXPECT_EQ(LoadError("transport:\n  profiles_file: [a]\n").reason(), "expected a string");
  EXPECT_EQ(LoadError("transport: 5\n").reason(), "expected a map of keys");
}

TEST_F(ConfigTest, IntegerOutOfRangeForItsType) {
  const ConfigError e = LoadError("transport:\n  domain_id: 99999999999\n");
  EXPECT_EQ(e.key(), "transport.domain_id");
  EXPECT_EQ(e.reason(), "integer out of range for this key");
}

TEST_F(ConfigTest, ValidateNamesKeyValueAndFile) {
  const ConfigError e = LoadError("transport:\n  domain_id: 500\n");
  EXPECT_EQ(e.key(), "transport.domain_id");
  EXPECT_EQ(e.value(), "500");
  EXPECT_NE(e.source().find(".yaml"), std::string::npos);
  EXPECT_EQ(LoadError("logging:\n  level: loud\n").key(), "logging.level");
  EXPECT_EQ(LoadError("transport:\n  discovery_server: nohostport\n").key(),
            "transport.discovery_server");
  EXPECT_EQ(LoadError("transport:\n  shm_segment_mb: 0\n").key(), "transport.shm_segment_mb");
}

TEST_F(ConfigTest, PrecisionIsAutoFloat32OrBfloat16) {
  const ConfigError e = LoadError("learner:\n  precision: float16\n");
  EXPECT_EQ(e.key(), "learner.precision");
  EXPECT_EQ(e.value(), "float16");
  for (const char* precision : {"auto", "float32", "bfloat16"}) {
    EXPECT_EQ(LoadConfig<run::RunConfig>(Write(std::string("learner: {precision: ") + precision + "}\n")).learner.precision,
              precision);
  }
}

// A partition name with '*' would be a pattern matching every run.
TEST_F(ConfigTest, ARunIdThatWouldMatchOtherRunsIsRefused) {
  EXPECT_EQ(LoadError("transport:\n  run_id: \"run-*\"\n").key(), "transport.run_id");
  EXPECT_EQ(LoadError("transport:\n  run_id: a?c\n").key(), "transport.run_id");
  EXPECT_NE(NewRunId(), NewRunId());
  EXPECT_EQ(RunPartition(""), "");
  EXPECT_EQ(RunPartition("b7"), "trackgym.run.b7");
}

TEST_F(ConfigTest, TheNetworkMustFitTheEnvironment) {
  const ConfigError e = LoadError("env:\n  camera: {width: 256, height: 90}\nmodel: {width: 200}\n");
  EXPECT_EQ(e.key(), "model.height");
  EXPECT_NO_THROW(LoadConfig<run::RunConfig>(
      Write("env:\n  camera: {width: 256, height: 90}\nmodel: {width: 256, height: 90}\n")));
  EXPECT_EQ(LoadError("learner:\n  algorithm: rainbow\n").key(), "learner.algorithm");
}

TEST_F(ConfigTest, TheNetworksInputFollowsTheCameraUnlessItsSizeIsSet) {
  const auto followed = LoadConfig<run::RunConfig>(Write("{}\n"), {"env.camera.width=256", "env.camera.height=90"});
  EXPECT_EQ(followed.model.width, 256);
  EXPECT_EQ(followed.model.height, 90);
  const auto from_file = LoadConfig<run::RunConfig>(Write("env:\n  camera: {width: 64, height: 48}\n"));
  EXPECT_EQ(from_file.model.width, 64);
  EXPECT_EQ(from_file.model.height, 48);
  // A size set to something else is the user's statement, and must fit.
  try {
    LoadConfig<run::RunConfig>(Write("{}\n"), {"env.camera.width=256", "model.width=200"});
    ADD_FAILURE() << "a network of another width than the camera";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "model.width");
  }
}

TEST_F(ConfigTest, TheNetworksVectorInputFollowsTheRangeRateReadingUnlessItsSizeIsSet) {
  const auto paper = LoadConfig<run::RunConfig>(Write("{}\n"));
  EXPECT_EQ(paper.model.vector_dim, 10);
  const auto with_rate = LoadConfig<run::RunConfig>(Write("{}\n"), {"env.observation.range_rate=true"});
  EXPECT_EQ(with_rate.model.vector_dim, 11);
  ASSERT_EQ(with_rate.model.vector_scale.size(), size_t{11});
  EXPECT_EQ(std::vector<double>(with_rate.model.vector_scale.begin(), with_rate.model.vector_scale.end() - 1),
            paper.model.vector_scale);
  EXPECT_GT(with_rate.model.vector_scale.back(), 0);
  try {
    // A scale of its own for the paper's ten readings states the network's input.
    LoadConfig<run::RunConfig>(Write("model:\n  vector_scale: [1, 1, 1, 10, 100, 100, 100, 100, 10, 100]\n"),
                               {"env.observation.range_rate=true"});
    ADD_FAILURE() << "a network without the range rate's input";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "model.vector_dim");
    EXPECT_NE(std::string(e.what()).find("11"), std::string::npos) << e.what();
  }
}

TEST_F(ConfigTest, EvaluationLevelIsTheLevelPoliciesAreEvaluatedAt) {
  const auto no_evaluation_level = LoadConfig<run::RunConfig>(Write("env:\n  curriculum: {level: 1, max_level: 3}\n"));
  EXPECT_EQ(EvaluationEnv(no_evaluation_level).curriculum.level, 1) << "-1 keeps env.curriculum.level";
  const auto curriculum = LoadConfig<run::RunConfig>(
      Write("env:\n  curriculum: {max_level: 3}\ntraining:\n  evaluation: {level: 3}\n"));
  EXPECT_EQ(curriculum.env.curriculum.level, 0) << "training still starts at level 0";
  EXPECT_EQ(EvaluationEnv(curriculum).curriculum.level, 3);
  EXPECT_EQ(LoadError("env:\n  curriculum: {max_level: 3}\ntraining:\n  evaluation: {level: 4}\n").key(),
            "training.evaluation.level");
  EXPECT_EQ(LoadError("training:\n  evaluation: {level: -2}\n").key(), "training.evaluation.level");
}

TEST_F(ConfigTest, NestedValidateErrorsArePrefixed) {
  try {
    LoadConfigFromYaml<Outer>(YAML::Load("inner: {gain: -1}"), "inline");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "inner.gain");
    EXPECT_EQ(e.source(), "inline");
  }
}

TEST_F(ConfigTest, ListElementErrorsNameTheIndex) {
  try {
    LoadConfigFromYaml<Outer>(YAML::Load("inner: {sizes: [1, x, 3]}"), "inline");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "inner.sizes[1]");
    EXPECT_EQ(e.value(), "x");
  }
}

TEST_F(ConfigTest, MissingFileAndBrokenYamlAreReported) {
  try {
    LoadConfig<run::RunConfig>(dir_.path() + "/absent.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.reason(), "config file not found");
    EXPECT_NE(e.source().find("absent.yaml"), std::string::npos);
  }
  EXPECT_NE(LoadError("transport: [unclosed\n").reason().find("not valid YAML"), std::string::npos);
}

TEST_F(ConfigTest, OverridesApplyAfterTheFile) {
  const auto config = LoadConfig<run::RunConfig>(
      Write("transport:\n  domain_id: 4\n"),
      {"transport.domain_id=12", "transport.initial_peers=[a, b]", "logging.level=debug"});
  EXPECT_EQ(config.transport.domain_id, 12);
  EXPECT_EQ(config.transport.initial_peers, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(config.logging.level, "debug");
}

TEST_F(ConfigTest, BadOverridesNameTheOverride) {
  const ConfigError unknown = LoadError("", {"transport.domainid=3"});
  EXPECT_EQ(unknown.key(), "transport.domainid");
  EXPECT_EQ(unknown.source(), "--set transport.domainid=3");
  EXPECT_EQ(LoadError("", {"transport.domain_id"}).source(), "--set");
  EXPECT_EQ(LoadError("", {"transport..domain_id=1"}).reason(), "empty component in key path");
  const ConfigError invalid = LoadError("", {"transport.domain_id=900"});
  EXPECT_EQ(invalid.key(), "transport.domain_id");
  EXPECT_NE(invalid.source().find("--set"), std::string::npos);
}

}  // namespace
}  // namespace trackgym
