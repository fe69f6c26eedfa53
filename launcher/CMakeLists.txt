# launcher/: the `trackgym` command — local training clusters (process
# supervision, progress, learning-curve plots), evaluation, and `play`.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
# The discovery server of trackgym train --listen (Debian's fastdds-tools).
find_program(FAST_DISCOVERY_SERVER_PATH fast-discovery-server REQUIRED)

# What Fast DDS leaves in /dev/shm (no DDS, for the tests of any process too).
add_library(trackgym_shm_janitor STATIC src/shm_janitor.cc)
target_include_directories(trackgym_shm_janitor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
trackgym_strict_warnings(trackgym_shm_janitor)

add_library(trackgym_launcher STATIC
  src/actor_slots.cc
  src/checkpoint_evaluator.cc
  src/checkpoint_paths.cc
  src/cluster_progress.cc
  src/crash_loop_detector.cc
  src/duration.cc
  src/eval_command.cc
  src/experiment_eta.cc
  src/experiment_report.cc
  src/experiment_runner.cc
  src/experiment_spec.cc
  src/joined_actors.cc
  src/learning_curves.cc
  src/lobby_client.cc
  src/lobby_server.cc
  src/policy_evaluation.cc
  src/process_supervisor.cc
  src/socket_buffer_check.cc
  src/train_cluster.cc
  src/train_run.cc)
target_include_directories(trackgym_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${OpenCV_INCLUDE_DIRS})
target_link_libraries(trackgym_launcher PUBLIC trackgym_shm_janitor trackgym_transport trackgym_actor trackgym_learning trackgym_sim_video trackgym_run trackgym_replay ${OpenCV_LIBS})
trackgym_strict_warnings(trackgym_launcher)

add_executable(trackgym tools/trackgym_main.cc)
target_link_libraries(trackgym PRIVATE trackgym_launcher trackgym_replay CLI11::CLI11)
# Where the build put the tools, for running from the build tree; installed,
# they are found next to `trackgym`.
target_compile_definitions(trackgym PRIVATE
  TRACKGYM_ACTOR_PATH="$<TARGET_FILE:trackgym-actor>"
  TRACKGYM_LEARNER_PATH="$<TARGET_FILE:trackgym-learner>"
  TRACKGYM_REPLAY_PATH="$<TARGET_FILE:trackgym-replay>"
  TRACKGYM_PLAY_PATH="$<TARGET_FILE:trackgym-play>"
  TRACKGYM_DISCOVERY_SERVER_PATH="${FAST_DISCOVERY_SERVER_PATH}")
add_dependencies(trackgym trackgym-actor trackgym-learner trackgym-replay trackgym-play)
trackgym_strict_warnings(trackgym)
install(TARGETS trackgym RUNTIME DESTINATION bin)
