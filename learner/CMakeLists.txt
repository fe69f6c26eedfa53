# learner/: the Q-network and the learning math on LibTorch, usable without
# DDS or the simulator. Few translation units include <torch/torch.h>
# (~20 s and ~1.2 GB each to compile).

# The configs alone, without LibTorch, for any component that reads them.
add_library(trackgym_learner_config STATIC src/learner_config.cc src/training_config.cc)
target_include_directories(trackgym_learner_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trackgym_learner_config PUBLIC trackgym_core)
trackgym_strict_warnings(trackgym_learner_config)

add_library(trackgym_learning STATIC
  src/acting_policy.cc
  src/batch_builder.cc
  src/curriculum_tracker.cc
  src/exploration.cc
  src/learner_checkpoint.cc
  src/observation_tensors.cc
  src/q_network.cc
  src/r2d2_learner.cc
  src/sequence_targets.cc
  src/weights_blob.cc
  src/weights_message.cc)
target_include_directories(trackgym_learning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trackgym_learning PUBLIC trackgym_learner_config trackgym_transport ${TORCH_LIBRARIES})
trackgym_strict_warnings(trackgym_learning)

add_executable(trackgym-learner tools/trackgym_learner_main.cc)
target_link_libraries(trackgym-learner PRIVATE trackgym_learning trackgym_config CLI11::CLI11)
trackgym_strict_warnings(trackgym-learner)
install(TARGETS trackgym-learner RUNTIME DESTINATION bin)
