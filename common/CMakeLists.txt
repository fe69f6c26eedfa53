# Shared code: status, config, logging, DDS transport, process skeleton.
add_library(trackgym_common STATIC
  src/application.cc
  src/cdr_layout.cc
  src/checkpoint_directory.cc
  src/checksum.cc
  src/config_error.cc
  src/config_loader.cc
  src/dds_participant.cc
  src/experience_acknowledger.cc
  src/experience_publisher.cc
  src/durable_file.cc
  src/frame_codec.cc
  src/guarded_pub_sub_type.cc
  src/host_port.cc
  src/logging_config.cc
  src/memory_reuse.cc
  src/message_validation.cc
  src/process_status.cc
  src/record_file.cc
  src/run_directory_lock.cc
  src/security_files.cc
  src/status.cc
  src/transport_config.cc
  src/wire_enums.cc
  src/yaml_archive.cc)
target_include_directories(trackgym_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(trackgym_common PRIVATE
  TRACKGYM_SOURCE_DEPLOY_DIR="${TRACKGYM_SOURCE_DEPLOY_DIR}")
target_link_libraries(trackgym_common PUBLIC
  trackgym_idl fastrtps fastcdr yaml-cpp spdlog::spdlog fmt::fmt Threads::Threads
  PRIVATE ZLIB::ZLIB zstd::libzstd_shared)
set_target_properties(trackgym_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
trackgym_strict_warnings(trackgym_common)

install(FILES ${TRACKGYM_SOURCE_DEPLOY_DIR}/dds/trackgym_profiles.xml
        DESTINATION share/trackgym)
