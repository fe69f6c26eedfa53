# policy/: the network an actor acts with and the learner trains — its
# shape, the frame contract, exploration, the weights blob and its message.

# What needs no LibTorch: the model config, exploration schedules, precision.
add_library(trackgym_policy_config STATIC src/model_config.cc src/epsilon_schedule.cc src/exploration.cc
  src/precision.cc)
target_include_directories(trackgym_policy_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trackgym_policy_config PUBLIC trackgym_core)
trackgym_strict_warnings(trackgym_policy_config)

# The Q-network on LibTorch. Of its translation units only weights_message.cc
# does not include <torch/torch.h> (~20 s and ~1.2 GB each to compile).
add_library(trackgym_policy STATIC
  src/acting_policy.cc
  src/network_weights.cc
  src/observation_tensors.cc
  src/q_network.cc
  src/weights_message.cc)
target_include_directories(trackgym_policy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trackgym_policy PUBLIC trackgym_policy_config trackgym_transport ${TORCH_LIBRARIES})
trackgym_strict_warnings(trackgym_policy)
