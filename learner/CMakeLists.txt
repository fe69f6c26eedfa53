# learner/: the learning math on LibTorch (R2D2 targets and loss, batches,
# curriculum, checkpoints), usable without the simulator; the network itself
# is policy/.

# The configs alone, without LibTorch, for any component that reads them.
add_library(trackgym_learner_config STATIC src/learner_config.cc src/training_config.cc src/training_state.cc)
target_include_directories(trackgym_learner_config PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                          $<INSTALL_INTERFACE:include>)
target_link_libraries(trackgym_learner_config PUBLIC trackgym_policy_config)
trackgym_strict_warnings(trackgym_learner_config)

# A checkpoint's policy without a learner (LoadPolicy), and the checkpoint
# files' verification the learner shares; no DDS.
add_library(trackgym_policy_loader STATIC src/checkpoint_files.cc src/load_policy.cc)
target_include_directories(trackgym_policy_loader PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                         $<INSTALL_INTERFACE:include>)
target_link_libraries(trackgym_policy_loader PUBLIC trackgym_policy PRIVATE trackgym_learner_config)
trackgym_strict_warnings(trackgym_policy_loader)

# Value rescaling, shared by the learner's targets and the actors' priorities.
add_library(trackgym_value_rescaling STATIC src/value_rescaling.cc)
target_include_directories(trackgym_value_rescaling PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                           $<INSTALL_INTERFACE:include>)
target_link_libraries(trackgym_value_rescaling PUBLIC ${TORCH_LIBRARIES})
trackgym_strict_warnings(trackgym_value_rescaling)

add_library(trackgym_learning STATIC
  src/batch_builder.cc
  src/curriculum_tracker.cc
  src/learner_checkpoint.cc
  src/r2d2_learner.cc
  src/sequence_targets.cc)
target_include_directories(trackgym_learning PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:include>)
# The batch builder reads the replay's sample batches (msg::SampleBatch) directly.
target_link_libraries(trackgym_learning PUBLIC trackgym_learner_config trackgym_policy_loader trackgym_transport
  trackgym_value_rescaling)
trackgym_strict_warnings(trackgym_learning)

# The learner process's service, over a LearnerLink (DDS or a test's).
add_library(trackgym_learner_service STATIC src/dds_learner_link.cc src/learner_service.cc)
target_link_libraries(trackgym_learner_service PUBLIC trackgym_learning trackgym_policy_message trackgym_transport)
trackgym_strict_warnings(trackgym_learner_service)

add_executable(trackgym-learner tools/trackgym_learner_main.cc)
target_link_libraries(trackgym-learner PRIVATE trackgym_learner_service trackgym_run CLI11::CLI11)
trackgym_strict_warnings(trackgym-learner)
install(TARGETS trackgym-learner RUNTIME DESTINATION bin)

# TrackGym::policy_loader (with the config it reads a checkpoint's state with)
# for find_package(TrackGym) users; TrackGym::learning and
# TrackGym::learner_service with COMPONENTS services.
set_target_properties(trackgym_learner_config PROPERTIES EXPORT_NAME learner_config)
set_target_properties(trackgym_policy_loader PROPERTIES EXPORT_NAME policy_loader)
set_target_properties(trackgym_value_rescaling PROPERTIES EXPORT_NAME value_rescaling)
set_target_properties(trackgym_learning PROPERTIES EXPORT_NAME learning)
set_target_properties(trackgym_learner_service PROPERTIES EXPORT_NAME learner_service)
install(TARGETS trackgym_learner_config trackgym_policy_loader EXPORT TrackGymTargets ARCHIVE DESTINATION lib)
install(TARGETS trackgym_value_rescaling trackgym_learning trackgym_learner_service EXPORT TrackGymServicesTargets ARCHIVE DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
