# policy/: the network an actor acts with and the learner trains — its
# shape, the frame contract, exploration, the weights blob and its message.

# What needs no LibTorch: the model config, exploration schedules, precision.
add_library(trackgym_policy_config STATIC src/model_config.cc src/epsilon_schedule.cc src/exploration.cc
  src/precision.cc)
target_include_directories(trackgym_policy_config PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                         $<INSTALL_INTERFACE:include>)
target_link_libraries(trackgym_policy_config PUBLIC trackgym_core)
trackgym_strict_warnings(trackgym_policy_config)

# The Q-network on LibTorch, without DDS (each of these translation units
# includes <torch/torch.h>: ~20 s and ~1.2 GB to compile).
add_library(trackgym_policy STATIC
  src/acting_policy.cc
  src/libtorch_settings.cc
  src/network_weights.cc
  src/observation_tensors.cc
  src/q_network.cc)
target_include_directories(trackgym_policy PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:include>)
target_link_libraries(trackgym_policy PUBLIC trackgym_policy_config ${TORCH_LIBRARIES})
trackgym_strict_warnings(trackgym_policy)

# The weights blob as a DDS message (msg::Weights), for the services; no LibTorch.
add_library(trackgym_policy_message STATIC src/weights_message.cc)
target_link_libraries(trackgym_policy_message PUBLIC trackgym_policy_config trackgym_transport)
trackgym_strict_warnings(trackgym_policy_message)

# TrackGym::policy and TrackGym::policy_config for find_package(TrackGym) users.
set_target_properties(trackgym_policy_config PROPERTIES EXPORT_NAME policy_config)
set_target_properties(trackgym_policy PROPERTIES EXPORT_NAME policy)
install(TARGETS trackgym_policy_config trackgym_policy EXPORT TrackGymTargets ARCHIVE DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
set_target_properties(trackgym_policy_message PROPERTIES EXPORT_NAME policy_message)
install(TARGETS trackgym_policy_message EXPORT TrackGymServicesTargets ARCHIVE DESTINATION lib)
