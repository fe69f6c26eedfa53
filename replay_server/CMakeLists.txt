# replay_server/: the prioritized sequence replay (table, samplers, remover,
# rate limiter, checkpoints) — testable without DDS.

# The replay's config sections alone, for any component that reads them.
add_library(trackgym_replay_config STATIC src/replay_config.cc src/table_config.cc)
target_include_directories(trackgym_replay_config PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                          $<INSTALL_INTERFACE:include>)
target_link_libraries(trackgym_replay_config PUBLIC trackgym_core)
trackgym_strict_warnings(trackgym_replay_config)

add_library(trackgym_replay STATIC
  src/experience_log.cc
  src/experience_log_player.cc
  src/log_feeder.cc
  src/prioritized_sampler.cc
  src/rate_limiter.cc
  src/replay_service.cc
  src/sum_tree.cc
  src/table.cc
  src/table_restore.cc
  src/uniform_sampler.cc)
target_include_directories(trackgym_replay PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:include>)
target_link_libraries(trackgym_replay PUBLIC trackgym_replay_config trackgym_transport)
trackgym_strict_warnings(trackgym_replay)

add_executable(trackgym-replay tools/trackgym_replay_main.cc)
target_link_libraries(trackgym-replay PRIVATE trackgym_replay trackgym_run CLI11::CLI11)
trackgym_strict_warnings(trackgym-replay)
install(TARGETS trackgym-replay RUNTIME DESTINATION bin)

add_executable(trackgym-play tools/trackgym_play_main.cc)
target_link_libraries(trackgym-play PRIVATE trackgym_replay CLI11::CLI11)
trackgym_strict_warnings(trackgym-play)
install(TARGETS trackgym-play RUNTIME DESTINATION bin)

# TrackGym::replay_config and TrackGym::replay for find_package(TrackGym
# COMPONENTS services) users.
set_target_properties(trackgym_replay_config PROPERTIES EXPORT_NAME replay_config)
set_target_properties(trackgym_replay PROPERTIES EXPORT_NAME replay)
install(TARGETS trackgym_replay_config trackgym_replay EXPORT TrackGymServicesTargets ARCHIVE DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
