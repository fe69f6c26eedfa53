include(GoogleTest)

# Test support without DDS: the fixture that fails on any warning, child
# processes, temporary directories, text files.
add_library(trackgym_test_fixture STATIC
  support/child_process.cc
  support/log_guard.cc
  support/text_file.cc)
target_include_directories(trackgym_test_fixture PUBLIC support)
target_link_libraries(trackgym_test_fixture PUBLIC trackgym_core GTest::gtest)
trackgym_strict_warnings(trackgym_test_fixture)

# ... and with the message generators every DDS, replay and learner test uses.
add_library(trackgym_test_support STATIC support/sample_messages.cc)
target_link_libraries(trackgym_test_support PUBLIC trackgym_test_fixture trackgym_transport)
trackgym_strict_warnings(trackgym_test_support)

# Unit tests of common/ (no DDS traffic).
add_executable(common_tests
  common/bounded_queue_test.cc
  common/check_test.cc
  common/cdr_layout_test.cc
  common/config_test.cc
  common/deadline_test.cc
  common/durable_file_test.cc
  common/durable_file_writer_test.cc
  common/frame_codec_test.cc
  common/message_validation_test.cc
  common/record_file_test.cc)
target_link_libraries(common_tests PRIVATE trackgym_test_support trackgym_run trackgym_replay GTest::gtest_main)
target_compile_definitions(common_tests PRIVATE TRACKGYM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
trackgym_strict_warnings(common_tests)
gtest_discover_tests(common_tests TEST_PREFIX "common." DISCOVERY_TIMEOUT 60)

# Learner checkpoints made and read by a real learner, for the tests of what
# reads them (one LibTorch translation unit instead of one in each test).
add_library(trackgym_test_checkpoints STATIC support/learner_checkpoints.cc)
target_include_directories(trackgym_test_checkpoints PUBLIC support)
target_link_libraries(trackgym_test_checkpoints PUBLIC trackgym_learning)
trackgym_strict_warnings(trackgym_test_checkpoints)

# Multi-process transport tests: the test process and dds_peer processes.
add_executable(dds_peer dds/dds_peer.cc)
target_link_libraries(dds_peer PRIVATE trackgym_test_support CLI11::CLI11)
trackgym_strict_warnings(dds_peer)

find_program(FAST_DISCOVERY_SERVER fast-discovery-server REQUIRED)
add_executable(transport_tests dds/transport_test.cc)
target_include_directories(transport_tests PRIVATE dds)
target_compile_definitions(transport_tests PRIVATE
  DDS_PEER_PATH="$<TARGET_FILE:dds_peer>" DISCOVERY_SERVER_PATH="${FAST_DISCOVERY_SERVER}"
  DDS_PROFILES_PATH="${PROJECT_SOURCE_DIR}/deploy/dds/trackgym_profiles.xml")
target_link_libraries(transport_tests PRIVATE trackgym_test_support trackgym_shm_janitor GTest::gtest_main)
add_dependencies(transport_tests dds_peer)
trackgym_strict_warnings(transport_tests)
gtest_discover_tests(transport_tests TEST_PREFIX "dds." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300)

# Simulator tests (real ODE and OSMesa).
add_executable(sim_tests
  sim/baseline_test.cc
  sim/camera_test.cc
  sim/env_test.cc
  sim/flight_test.cc
  sim/reward_test.cc
  sim/scene_test.cc
  sim/vector_env_test.cc)
target_link_libraries(sim_tests PRIVATE trackgym_test_fixture trackgym_sim GTest::gtest_main)
trackgym_strict_warnings(sim_tests)
gtest_discover_tests(sim_tests TEST_PREFIX "sim." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
# The simulator is usable without DDS: its test binary (the library, its
# fixture, gtest) must not need Fast DDS or the IDL types to load.
add_test(NAME sim.LinksWithoutDds
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/support/needs_none_of.sh $<TARGET_FILE:sim_tests> libfastrtps libfastcdr)

# Learning-core tests (real LibTorch).
add_executable(learner_tests
  learner/curriculum_tracker_test.cc
  learner/learner_test.cc
  learner/learner_service_test.cc
  learner/memory_task_test.cc
  learner/targets_test.cc)
target_include_directories(learner_tests PRIVATE learner policy)
target_link_libraries(learner_tests PRIVATE trackgym_test_support trackgym_learner_service trackgym_run GTest::gtest_main)
trackgym_strict_warnings(learner_tests)
gtest_discover_tests(learner_tests TEST_PREFIX "learner." DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 300)

# The network, its weights and exploration (real LibTorch).
add_executable(policy_tests policy/exploration_test.cc policy/network_test.cc policy/precision_test.cc)
target_include_directories(policy_tests PRIVATE policy)
target_link_libraries(policy_tests PRIVATE trackgym_test_fixture trackgym_policy GTest::gtest_main)
trackgym_strict_warnings(policy_tests)
gtest_discover_tests(policy_tests TEST_PREFIX "policy." DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 300)
# The network is usable without DDS (TrackGym::policy): its tests load without Fast DDS.
add_test(NAME policy.LinksWithoutDds
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/support/needs_none_of.sh $<TARGET_FILE:policy_tests> libfastrtps libfastcdr)

# Replay table tests (no DDS).
add_executable(replay_tests replay/experience_log_test.cc replay/log_feeder_test.cc replay/sampler_test.cc
  replay/table_restore_test.cc replay/table_test.cc)
target_link_libraries(replay_tests PRIVATE trackgym_test_support trackgym_replay GTest::gtest_main)
trackgym_strict_warnings(replay_tests)
gtest_discover_tests(replay_tests TEST_PREFIX "replay." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The replay server process over DDS.
add_executable(replay_service_tests dds/replay_service_test.cc)
target_include_directories(replay_service_tests PRIVATE dds)
target_compile_definitions(replay_service_tests PRIVATE
  DDS_PEER_PATH="$<TARGET_FILE:dds_peer>" REPLAY_SERVER_PATH="$<TARGET_FILE:trackgym-replay>"
  PLAY_PATH="$<TARGET_FILE:trackgym-play>" TRACKGYM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(replay_service_tests PRIVATE trackgym_test_support trackgym_replay GTest::gtest_main)
add_dependencies(replay_service_tests dds_peer trackgym-replay trackgym-play)
trackgym_strict_warnings(replay_service_tests)
# It SIGKILLs a replay server, whose shared memory is orphaned until cleaned.
gtest_discover_tests(replay_service_tests TEST_PREFIX "dds." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 RESOURCE_LOCK dev_shm)

# Undecodable samples from a raw-CDR writer, into a reader and the replay server.
add_executable(hostile_traffic_tests dds/hostile_traffic_test.cc)
target_include_directories(hostile_traffic_tests PRIVATE dds)
target_compile_definitions(hostile_traffic_tests PRIVATE REPLAY_SERVER_PATH="$<TARGET_FILE:trackgym-replay>"
  TRACKGYM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(hostile_traffic_tests PRIVATE trackgym_test_support GTest::gtest_main)
add_dependencies(hostile_traffic_tests trackgym-replay)
trackgym_strict_warnings(hostile_traffic_tests)
gtest_discover_tests(hostile_traffic_tests TEST_PREFIX "dds." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The experience stream's flow control (publisher and acknowledgements), in one process.
add_executable(experience_publisher_tests dds/experience_publisher_test.cc)
target_link_libraries(experience_publisher_tests PRIVATE trackgym_test_support GTest::gtest_main)
trackgym_strict_warnings(experience_publisher_tests)
gtest_discover_tests(experience_publisher_tests TEST_PREFIX "dds." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# Actor pieces: sequences, exploration, actor/learner input parity (no DDS).
add_executable(actor_tests actor/actor_parts_test.cc actor/actor_service_test.cc actor/episode_runner_test.cc
  actor/sequence_builder_test.cc)
target_link_libraries(actor_tests PRIVATE trackgym_test_support trackgym_actor_service trackgym_learning trackgym_run GTest::gtest_main)
trackgym_strict_warnings(actor_tests)
gtest_discover_tests(actor_tests TEST_PREFIX "actor." DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 300)

# The launcher's parts (processes, plots, shared-memory cleanup, checkpoint
# evaluation; no DDS).
add_executable(launcher_tests launcher/launcher_parts_test.cc launcher/checkpoint_evaluator_test.cc
  launcher/actor_slots_test.cc launcher/socket_buffer_check_test.cc launcher/train_run_test.cc
  launcher/eval_command_test.cc)
target_link_libraries(launcher_tests PRIVATE trackgym_test_support trackgym_test_checkpoints trackgym_launcher GTest::gtest_main)
trackgym_strict_warnings(launcher_tests)
gtest_discover_tests(launcher_tests TEST_PREFIX "launcher." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# `trackgym train / eval` end to end: every process real, over Fast DDS.
add_executable(cluster_tests dds/cluster_test.cc)
target_compile_definitions(cluster_tests PRIVATE
  TRACKGYM_PATH="$<TARGET_FILE:trackgym>" TRACKGYM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(cluster_tests PRIVATE trackgym_test_support trackgym_launcher trackgym_replay GTest::gtest_main)
add_dependencies(cluster_tests trackgym)
trackgym_strict_warnings(cluster_tests)
# The cluster and experiment tests SIGKILL processes that use shared memory
# and then assert nothing is left in /dev/shm: never run them side by side.
gtest_discover_tests(cluster_tests TEST_PREFIX "cluster." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 RESOURCE_LOCK dev_shm)

# `trackgym experiment` end to end (a tiny grid of real training runs).
add_executable(experiment_tests launcher/experiment_test.cc)
target_compile_definitions(experiment_tests PRIVATE
  TRACKGYM_PATH="$<TARGET_FILE:trackgym>" TRACKGYM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(experiment_tests PRIVATE trackgym_test_support trackgym_test_checkpoints trackgym_launcher GTest::gtest_main)
add_dependencies(experiment_tests trackgym)
trackgym_strict_warnings(experiment_tests)
gtest_discover_tests(experiment_tests TEST_PREFIX "experiment." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 RESOURCE_LOCK dev_shm)

# Replay + learner and an actor in two network namespaces (root only; skips otherwise).
find_program(IP_PROGRAM ip PATHS /usr/sbin /sbin /usr/bin /bin REQUIRED)
add_executable(netns_tests dds/netns_test.cc)
target_compile_definitions(netns_tests PRIVATE
  TRACKGYM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" IP_PATH="${IP_PROGRAM}"
  DISCOVERY_SERVER_PATH="${FAST_DISCOVERY_SERVER}" REPLAY_SERVER_PATH="$<TARGET_FILE:trackgym-replay>"
  LEARNER_PATH="$<TARGET_FILE:trackgym-learner>" ACTOR_PATH="$<TARGET_FILE:trackgym-actor>"
  TRACKGYM_PATH="$<TARGET_FILE:trackgym>" DDS_PROFILES_PATH="${PROJECT_SOURCE_DIR}/deploy/dds/trackgym_profiles.xml")
target_link_libraries(netns_tests PRIVATE trackgym_test_support trackgym_shm_janitor GTest::gtest_main)
add_dependencies(netns_tests trackgym-replay trackgym-learner trackgym-actor trackgym)
trackgym_strict_warnings(netns_tests)
gtest_discover_tests(netns_tests TEST_PREFIX "netns." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The Python package (python/): pytest with Debian's python3, from the build tree.
if(TARGET _trackgym)
  foreach(suite drone_env vector_env examples policy)
    add_test(NAME python.${suite}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${PROJECT_SOURCE_DIR}/python/tests/test_${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${TRACKGYM_PYTHON_DIR};TRACKGYM_SOURCE_DIR=${PROJECT_SOURCE_DIR};TRACKGYM_BIN=$<TARGET_FILE:trackgym>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
  # It trains a real cluster, whose shared-memory files the cluster tests would see.
  set_tests_properties(python.policy PROPERTIES RESOURCE_LOCK dev_shm)
endif()

# The installed package, used from outside the tree (needs the whole build).
add_test(NAME install.FromOutsideTheTree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 "$<$<TARGET_EXISTS:_trackgym>:${Python_EXECUTABLE}>")
# It trains a short cluster, whose shared-memory files the cluster tests would see.
set_tests_properties(install.FromOutsideTheTree PROPERTIES TIMEOUT 600 RESOURCE_LOCK dev_shm)
