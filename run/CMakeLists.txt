# run/: the whole-run config (every component's section, composed and
# cross-checked) and preset resolution by name. The presets are in configs/.
add_library(trackgym_run STATIC src/preset_path.cc src/run_config.cc)
target_include_directories(trackgym_run PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:include>)
target_link_libraries(trackgym_run PUBLIC trackgym_transport trackgym_sim trackgym_actor_config trackgym_learner_config trackgym_replay_config)
trackgym_strict_warnings(trackgym_run)
target_compile_definitions(trackgym_run PRIVATE TRACKGYM_SOURCE_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")

# TrackGym::run (a whole run's config from a preset, and the services'
# sections of it) for find_package(TrackGym COMPONENTS services) users.
set_target_properties(trackgym_run PROPERTIES EXPORT_NAME run)
install(TARGETS trackgym_run EXPORT TrackGymServicesTargets ARCHIVE DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
