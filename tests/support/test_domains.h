#pragma once
// DDS domain ids owned by each test, so that parallel ctest runs never see
// each other's traffic. Keep them unique, and in 1..100: a domain d uses UDP
// ports from 7400 + 250·d, and above domain 101 those fall inside Linux's
// ephemeral range (32768–60999), where any process's outgoing socket may hold
// one (a CI run failed so: "Metatraffic multicast port 54650 cannot be
// opened", domain 189, and its participant discovered nothing).

namespace trackgym::testing::domains {
inline constexpr int kMessageTypesBase = 50;  // 50..57, one per message kind
inline constexpr int kLateJoinerWeights = 60;
inline constexpr int kExperienceStream = 61;
inline constexpr int kMalformed = 62;
inline constexpr int kCleanShutdown = 63;
inline constexpr int kDiscoveryServer = 64;
inline constexpr int kSignalStop = 65;
inline constexpr int kReplayService = 66;
inline constexpr int kReplayKill = 67;
inline constexpr int kPlay = 68;
inline constexpr int kCluster = 70;
inline constexpr int kNetns = 71;
inline constexpr int kExperiment = 72;
inline constexpr int kSignalBurst = 73;
inline constexpr int kServerKills = 74;
inline constexpr int kLogTail = 75;
inline constexpr int kUndecodable = 76;
inline constexpr int kUndecodableReplay = 77;
inline constexpr int kTwoRuns = 78;
inline constexpr int kTwoClusters = 79;
inline constexpr int kUndecodableTogether = 80;
inline constexpr int kFullDisk = 81;
inline constexpr int kKilledLauncher = 82;
inline constexpr int kFromLog = 83;
inline constexpr int kNetnsJoin = 84;
inline constexpr int kDeadServer = 85;
inline constexpr int kSecure = 86;
inline constexpr int kStuckReaders = 87;
inline constexpr int kFlowWindow = 88;
inline constexpr int kFlowNewServer = 89;
inline constexpr int kFlowNoServer = 90;
inline constexpr int kReaderIntoTraffic = 91;
inline constexpr int kTrainCluster = 92;
// python/tests/test_policy.py trains on this one (it cannot include this header).
inline constexpr int kPythonPolicy = 93;
inline constexpr int kPlayStop = 94;
// tests/install/install_test.sh trains on the first and composes services on the second.
inline constexpr int kInstalledTrain = 95;
inline constexpr int kInstalledServices = 96;
}  // namespace trackgym::testing::domains
