# sim/: the simulator (ODE physics, flight controller, OSMesa RGB-D camera,
# target, scenes, rewards) — usable on its own, without DDS or learning
# (tests/sim checks that nothing of Fast DDS is linked).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
# OSMesa only: linking -lGL as well gives black frames, silently.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(trackgym_sim STATIC
  src/baseline_policy.cc
  src/camera.cc
  src/drone_env.cc
  src/env_config.cc
  src/episode_tally.cc
  src/flight_controller.cc
  src/physics_world.cc
  src/reward.cc
  src/scene.cc
  src/scripted_pursuit.cc
  src/target_drone.cc
  src/vector_env.cc)
target_include_directories(trackgym_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:include>)
target_link_libraries(trackgym_sim PUBLIC trackgym_core Eigen3::Eigen PkgConfig::ODE PkgConfig::OSMESA Threads::Threads)
trackgym_strict_warnings(trackgym_sim)
# TrackGym::sim for find_package(TrackGym) users (cmake/TrackGymConfig.cmake.in).
set_target_properties(trackgym_sim PROPERTIES EXPORT_NAME sim)
install(TARGETS trackgym_sim EXPORT TrackGymTargets ARCHIVE DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
add_library(trackgym_sim_video STATIC src/episode_recorder.cc)
target_include_directories(trackgym_sim_video PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(trackgym_sim_video PUBLIC trackgym_sim ${OpenCV_LIBS} fmt::fmt)
trackgym_strict_warnings(trackgym_sim_video)

# The tool reads a whole run config (presets hold every section).
add_executable(trackgym-sim tools/trackgym_sim_main.cc)
target_link_libraries(trackgym-sim PRIVATE trackgym_sim_video trackgym_run CLI11::CLI11)
trackgym_strict_warnings(trackgym-sim)
install(TARGETS trackgym-sim RUNTIME DESTINATION bin)
