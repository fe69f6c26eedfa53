# learner/: the learning math on LibTorch (R2D2 targets and loss, batches,
# curriculum, checkpoints), usable without the simulator; the network itself
# is policy/.

# The configs alone, without LibTorch, for any component that reads them.
add_library(trackgym_learner_config STATIC src/learner_config.cc src/training_config.cc)
target_include_directories(trackgym_learner_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trackgym_learner_config PUBLIC trackgym_policy_config)
trackgym_strict_warnings(trackgym_learner_config)

add_library(trackgym_learning STATIC
  src/batch_builder.cc
  src/curriculum_tracker.cc
  src/learner_checkpoint.cc
  src/r2d2_learner.cc
  src/sequence_targets.cc)
target_include_directories(trackgym_learning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The batch builder reads the replay's sample batches (msg::SampleBatch) directly.
target_link_libraries(trackgym_learning PUBLIC trackgym_learner_config trackgym_policy trackgym_transport)
trackgym_strict_warnings(trackgym_learning)

# The learner process's service, over a LearnerLink (DDS or a test's).
add_library(trackgym_learner_service STATIC src/dds_learner_link.cc src/learner_service.cc)
target_link_libraries(trackgym_learner_service PUBLIC trackgym_learning trackgym_policy_message trackgym_transport)
trackgym_strict_warnings(trackgym_learner_service)

add_executable(trackgym-learner tools/trackgym_learner_main.cc)
target_link_libraries(trackgym-learner PRIVATE trackgym_learner_service trackgym_run CLI11::CLI11)
trackgym_strict_warnings(trackgym-learner)
install(TARGETS trackgym-learner RUNTIME DESTINATION bin)
