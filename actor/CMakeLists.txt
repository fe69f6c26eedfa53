# actor/: what an actor process adds to the simulator (sim/) and the policy
# (policy/): observation encoding, frame stacks for acting, cutting episodes
# into sequences, ActorService and trackgym-actor.

# The actor's config alone, without LibTorch.
add_library(trackgym_actor_config STATIC src/actor_config.cc)
target_include_directories(trackgym_actor_config PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                         $<INSTALL_INTERFACE:include>)
target_link_libraries(trackgym_actor_config PUBLIC trackgym_policy_config)
trackgym_strict_warnings(trackgym_actor_config)

add_library(trackgym_actor STATIC
  src/episode_level.cc
  src/episode_target.cc
  src/episode_runner.cc
  src/frame_history.cc
  src/observation_encoder.cc
  src/run_seeds.cc
  src/sequence_builder.cc
  src/weights_follower.cc)
target_include_directories(trackgym_actor PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:include>)
target_link_libraries(trackgym_actor PUBLIC trackgym_sim trackgym_transport trackgym_actor_config trackgym_learner_config trackgym_policy
  trackgym_policy_message trackgym_value_rescaling)
trackgym_strict_warnings(trackgym_actor)

# The actor process's service, over an ActorLink (DDS or a test's).
add_library(trackgym_actor_service STATIC src/actor_service.cc src/dds_actor_link.cc)
target_link_libraries(trackgym_actor_service PUBLIC trackgym_actor)
trackgym_strict_warnings(trackgym_actor_service)

add_executable(trackgym-actor tools/trackgym_actor_main.cc)
target_link_libraries(trackgym-actor PRIVATE trackgym_actor_service trackgym_run CLI11::CLI11)
trackgym_strict_warnings(trackgym-actor)
install(TARGETS trackgym-actor RUNTIME DESTINATION bin)

# TrackGym::actor_config, TrackGym::actor, TrackGym::actor_service for
# find_package(TrackGym COMPONENTS services) users.
set_target_properties(trackgym_actor_config PROPERTIES EXPORT_NAME actor_config)
set_target_properties(trackgym_actor PROPERTIES EXPORT_NAME actor)
set_target_properties(trackgym_actor_service PROPERTIES EXPORT_NAME actor_service)
install(TARGETS trackgym_actor_config trackgym_actor trackgym_actor_service EXPORT TrackGymServicesTargets
        ARCHIVE DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
