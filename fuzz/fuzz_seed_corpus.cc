// Writes the seed corpus of every fuzz target into DIR/<target>/: well-formed
// inputs (sample messages of each type, the default config, a log segment of
// three records, a replay checkpoint of three items) that the fuzzers mutate.
//   fuzz_seed_corpus DIR
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "sample_messages.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/run/run_config.h"
#include "trackgym/replay/experience_log.h"
#include "trackgym/replay/table.h"

namespace fs = std::filesystem;
using namespace trackgym;
using namespace trackgym::testing;

namespace {

void WriteFile(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

template <typename Message>
void WriteMessage(const fs::path& dir, uint8_t kind, const Message& message) {
  const std::vector<uint8_t> bytes = SerializeMessage(message);
  WriteFile(dir / ("kind-" + std::to_string(kind)), std::string(1, static_cast<char>(kind)) +
                                                        std::string(bytes.begin(), bytes.end()));
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seed_corpus DIR\n");
    return 2;
  }
  const fs::path root = argv[1];
  SequenceShape small;
  small.num_steps = 2;
  small.height = 4;
  small.width = 6;
  const fs::path messages = root / "fuzz_messages";
  WriteMessage(messages, 0, MakeSequence(1, 1, small));
  WriteMessage(messages, 1, MakeWeights(1, 2, 8));
  WriteMessage(messages, 2, MakeSampleRequest(1, 3));
  msg::SampleBatch batch = MakeSampleBatch(1, 4, 1);
  batch.sequences()[0] = MakeSequence(1, 2, small);
  WriteMessage(messages, 3, batch);
  WriteMessage(messages, 4, MakePriorityUpdate(1, 5, 3));
  WriteMessage(messages, 5, MakeEpisodeResult(1, 6));
  WriteMessage(messages, 6, MakeCurriculum(1, 7));
  WriteMessage(messages, 7, MakeProcessStatus(1, 8));

  WriteFile(root / "fuzz_config" / "defaults.yaml", ConfigToYaml(run::RunConfig{}));

  const fs::path scratch = fs::temp_directory_path() / ("trackgym-seed-corpus-" + std::to_string(::getpid()));
  {
    replay::ExperienceLogWriter log((scratch / "log").string(), 1 << 20);
    for (uint64_t i = 0; i < 3; ++i) {
      if (!log.Append(MakeSequence(2, i, small)).ok()) return 1;
    }
    if (!log.Flush().ok()) return 1;
  }
  const std::vector<std::string> segments = replay::LogSegments((scratch / "log").string());
  if (segments.empty()) return 1;
  WriteFile(root / "fuzz_experience_log" / "three-records", ReadFile(segments.front()));

  replay::Table table(replay::TableConfig{});
  for (uint64_t i = 0; i < 3; ++i) {
    if (!table.Insert(MakeSequence(3, i * 10, small), std::chrono::seconds(1)).ok()) return 1;
  }
  if (!table.Checkpoint((scratch / "checkpoint").string()).ok()) return 1;
  WriteFile(root / "fuzz_replay_checkpoint" / "three-items", ReadFile(scratch / "checkpoint" / "table.bin"));
  fs::remove_all(scratch);
  return 0;
}
