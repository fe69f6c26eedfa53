# The schema of a run's YAML file (the presets live beside it as *.yaml).
add_library(trackgym_config STATIC src/preset_path.cc src/trackgym_config.cc)
target_include_directories(trackgym_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trackgym_config PUBLIC trackgym_transport trackgym_sim trackgym_actor_config trackgym_learner_config trackgym_replay_config)
trackgym_strict_warnings(trackgym_config)
target_compile_definitions(trackgym_config PRIVATE TRACKGYM_SOURCE_CONFIGS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
install(FILES basic.yaml complex.yaml complex_indoor.yaml DESTINATION share/trackgym/configs)
