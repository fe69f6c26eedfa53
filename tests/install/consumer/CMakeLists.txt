# A project outside TrackGym's tree that uses the installed package.
cmake_minimum_required(VERSION 3.22)
project(trackgym_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(TrackGym 0.1 REQUIRED)
add_executable(step_env step_env.cc)
target_link_libraries(step_env PRIVATE TrackGym::sim)
target_compile_definitions(step_env PRIVATE TRACKGYM_PRESETS_DIR="${TrackGym_PRESETS_DIR}")
