cmake_minimum_required(VERSION 3.22)
project(trackgym VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The Python module (python/) links the static libraries into a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TRACKGYM_BUILD_TESTS "Build the test suite" ON)
option(TRACKGYM_BUILD_BENCHMARKS "Build the benchmarks" ON)
# libFuzzer targets (fuzz/, run by bench/fuzz.sh): clang only; every
# library is then built with coverage, ASan and UBSan. A separate build tree.
option(TRACKGYM_FUZZ "Build the fuzz targets (clang)" OFF)
if(TRACKGYM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TRACKGYM_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++): libFuzzer is clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TrackGymWarnings)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(zstd REQUIRED)
find_package(Threads REQUIRED)
# Imported targets are directory-scoped: found here so that tests see them too.
find_package(Torch REQUIRED)

# Where executables find the DDS profiles when not installed.
set(TRACKGYM_SOURCE_DEPLOY_DIR ${CMAKE_CURRENT_SOURCE_DIR}/deploy)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(policy)
add_subdirectory(actor)
add_subdirectory(learner)
add_subdirectory(replay_server)
add_subdirectory(run)
add_subdirectory(configs)
add_subdirectory(launcher)
# find_package(TrackGym): TrackGym::core, TrackGym::sim (the environment), TrackGym::policy (the network),
# TrackGym::policy_loader (a checkpoint's policy); see cmake/TrackGymConfig.cmake.in.
include(CMakePackageConfigHelpers)
install(EXPORT TrackGymTargets NAMESPACE TrackGym:: DESTINATION lib/cmake/TrackGym)
# The services over Fast DDS: find_package(TrackGym COMPONENTS services).
install(EXPORT TrackGymServicesTargets NAMESPACE TrackGym:: DESTINATION lib/cmake/TrackGym)
set(TRACKGYM_DATA_INSTALL_DIR share/trackgym)
configure_package_config_file(cmake/TrackGymConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/TrackGymConfig.cmake
                              INSTALL_DESTINATION lib/cmake/TrackGym PATH_VARS TRACKGYM_DATA_INSTALL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/TrackGymConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/TrackGymConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/TrackGymConfigVersion.cmake
        DESTINATION lib/cmake/TrackGym)

option(TRACKGYM_BUILD_PYTHON "Build the Python module (pybind11, numpy)" ON)
if(TRACKGYM_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Benchmarks reuse the tests' message generators, so they need the tests.
if(TRACKGYM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  if(TRACKGYM_BUILD_BENCHMARKS)
    add_subdirectory(bench)
  endif()
  if(TRACKGYM_FUZZ)
    add_subdirectory(fuzz)  # its seed writer uses the tests' message generators
  endif()
endif()

# cpack -G DEB (in the build directory): a Debian package of what `cmake --install`
# installs, its dependencies computed from the shared libraries it links (dpkg-shlibdeps).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME trackgym)
set(CPACK_PACKAGE_CONTACT "TrackGym developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "drone interception by deep RL: simulator, DDS actor-learner cluster, Python module")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3-numpy")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
