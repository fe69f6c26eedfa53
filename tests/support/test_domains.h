#pragma once
// DDS domain ids owned by each test, so that parallel ctest runs never see
// each other's traffic (Fast DDS allows 0..232). Keep them unique.

namespace trackgym::testing::domains {
inline constexpr int kMessageTypesBase = 150;  // 150..157, one per message kind
inline constexpr int kLateJoinerWeights = 160;
inline constexpr int kExperienceStream = 161;
inline constexpr int kMalformed = 162;
inline constexpr int kCleanShutdown = 163;
inline constexpr int kDiscoveryServer = 164;
inline constexpr int kSignalStop = 165;
inline constexpr int kReplayService = 166;
inline constexpr int kReplayKill = 167;
inline constexpr int kPlay = 168;
inline constexpr int kCluster = 170;
inline constexpr int kNetns = 171;
inline constexpr int kExperiment = 172;
inline constexpr int kSignalBurst = 173;
inline constexpr int kServerKills = 174;
inline constexpr int kLogTail = 175;
inline constexpr int kUndecodable = 176;
inline constexpr int kUndecodableReplay = 177;
inline constexpr int kTwoRuns = 178;
inline constexpr int kTwoClusters = 179;
inline constexpr int kUndecodableTogether = 180;
inline constexpr int kFullDisk = 181;
inline constexpr int kKilledLauncher = 182;
inline constexpr int kFromLog = 183;
inline constexpr int kNetnsJoin = 184;
inline constexpr int kDeadServer = 185;
inline constexpr int kSecure = 186;
inline constexpr int kStuckReaders = 187;
inline constexpr int kFlowWindow = 188;
inline constexpr int kFlowNewServer = 189;
inline constexpr int kFlowNoServer = 190;
inline constexpr int kReaderIntoTraffic = 191;
inline constexpr int kTrainCluster = 192;
// python/tests/test_policy.py trains on this one (it cannot include this header).
inline constexpr int kPythonPolicy = 193;
inline constexpr int kPlayStop = 194;
// tests/install/install_test.sh trains on the first and composes services on the second.
inline constexpr int kInstalledTrain = 195;
inline constexpr int kInstalledServices = 196;
}  // namespace trackgym::testing::domains
