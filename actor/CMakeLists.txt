# actor/: the simulator (ODE physics, flight controller, OSMesa RGB-D camera,
# target, scenes, rewards) — usable on its own, without DDS or learning.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
# OSMesa only: linking -lGL as well gives black frames, silently.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(trackgym_sim STATIC
  src/camera.cc
  src/drone_env.cc
  src/env_config.cc
  src/flight_controller.cc
  src/physics_world.cc
  src/reward.cc
  src/scene.cc
  src/scripted_pursuit.cc
  src/target_drone.cc)
target_include_directories(trackgym_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trackgym_sim PUBLIC trackgym_common Eigen3::Eigen PkgConfig::ODE PkgConfig::OSMESA)
trackgym_strict_warnings(trackgym_sim)

# The actor's config alone, without LibTorch.
add_library(trackgym_actor_config STATIC src/actor_config.cc)
target_include_directories(trackgym_actor_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trackgym_actor_config PUBLIC trackgym_common)
trackgym_strict_warnings(trackgym_actor_config)

# What an actor process adds to the simulator: observation encoding, frame
# stacks for acting, exploration schedules, cutting episodes into sequences.
add_library(trackgym_actor STATIC
  src/episode_runner.cc
  src/epsilon_schedule.cc
  src/frame_history.cc
  src/observation_encoder.cc
  src/run_seeds.cc
  src/sequence_builder.cc
  src/weights_follower.cc)
target_include_directories(trackgym_actor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trackgym_actor PUBLIC trackgym_sim trackgym_actor_config trackgym_learning trackgym_config)
trackgym_strict_warnings(trackgym_actor)

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
add_library(trackgym_sim_video STATIC src/episode_recorder.cc)
target_include_directories(trackgym_sim_video PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(trackgym_sim_video PUBLIC trackgym_sim ${OpenCV_LIBS} fmt::fmt)
trackgym_strict_warnings(trackgym_sim_video)

add_executable(trackgym-sim tools/trackgym_sim_main.cc)
target_link_libraries(trackgym-sim PRIVATE trackgym_sim_video trackgym_config CLI11::CLI11)
trackgym_strict_warnings(trackgym-sim)
install(TARGETS trackgym-sim RUNTIME DESTINATION bin)

add_executable(trackgym-actor tools/trackgym_actor_main.cc)
target_link_libraries(trackgym-actor PRIVATE trackgym_actor trackgym_config CLI11::CLI11)
trackgym_strict_warnings(trackgym-actor)
install(TARGETS trackgym-actor RUNTIME DESTINATION bin)
