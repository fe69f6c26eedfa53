# Benchmarks: print figures; never part of the test suite.
add_executable(dds_throughput dds_throughput.cc)
target_link_libraries(dds_throughput PRIVATE trackgym_test_support CLI11::CLI11)
trackgym_strict_warnings(dds_throughput)

add_executable(sim_steps sim_steps.cc)
target_link_libraries(sim_steps PRIVATE trackgym_sim CLI11::CLI11)
trackgym_strict_warnings(sim_steps)

add_executable(learner_updates learner_updates.cc)
target_compile_definitions(learner_updates PRIVATE TRACKGYM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(learner_updates PRIVATE trackgym_learning trackgym_run CLI11::CLI11)
trackgym_strict_warnings(learner_updates)

add_executable(replay_table replay_table.cc)
target_link_libraries(replay_table PRIVATE trackgym_replay trackgym_test_support CLI11::CLI11)
trackgym_strict_warnings(replay_table)

add_executable(replay_ingest replay_ingest.cc)
target_compile_definitions(replay_ingest PRIVATE
  DDS_THROUGHPUT_PATH="$<TARGET_FILE:dds_throughput>" REPLAY_SERVER_PATH="$<TARGET_FILE:trackgym-replay>"
  INGEST_MODEL_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/ingest_model.yaml")
target_link_libraries(replay_ingest PRIVATE trackgym_test_support CLI11::CLI11)
add_dependencies(replay_ingest dds_throughput trackgym-replay)
trackgym_strict_warnings(replay_ingest)

add_executable(actor_steps actor_steps.cc)
target_link_libraries(actor_steps PRIVATE trackgym_actor trackgym_run CLI11::CLI11)
trackgym_strict_warnings(actor_steps)
