# common/: two libraries.
# trackgym_core: status, config (YAML <-> structs), logging, checksums, durable
# and record files, checkpoint directories, the process skeleton. No DDS.
add_library(trackgym_core STATIC
  core/src/application.cc
  core/src/check.cc
  core/src/checkpoint_directory.cc
  core/src/checksum.cc
  core/src/config_error.cc
  core/src/config_loader.cc
  core/src/durable_file.cc
  core/src/durable_file_writer.cc
  core/src/executable_dir.cc
  core/src/host_port.cc
  core/src/logging_config.cc
  core/src/memory_reuse.cc
  core/src/record_file.cc
  core/src/run_directory_lock.cc
  core/src/status.cc
  core/src/transport_config.cc
  core/src/wire_enums.cc
  core/src/yaml_archive.cc)
target_include_directories(trackgym_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>
                                                 $<INSTALL_INTERFACE:include>)
target_link_libraries(trackgym_core PUBLIC yaml-cpp spdlog::spdlog fmt::fmt Threads::Threads PRIVATE ZLIB::ZLIB)
set_target_properties(trackgym_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core)
install(TARGETS trackgym_core EXPORT TrackGymTargets ARCHIVE DESTINATION lib)
install(DIRECTORY core/include/ DESTINATION include)
trackgym_strict_warnings(trackgym_core)

# trackgym_transport: the DDS participant, typed writers and readers, topics,
# wire validation and layouts, the frame codec, the experience stream's flow
# control, DDS Security files, Fast DDS's log.
add_library(trackgym_transport STATIC
  transport/src/cdr_layout.cc
  transport/src/dds_participant.cc
  transport/src/dds_profiles.cc
  transport/src/experience_acknowledger.cc
  transport/src/experience_publisher.cc
  transport/src/fast_dds_log.cc
  transport/src/frame_codec.cc
  transport/src/guarded_pub_sub_type.cc
  transport/src/message_validation.cc
  transport/src/process_status.cc
  transport/src/security_files.cc)
target_include_directories(trackgym_transport PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/transport/include>
                                                      $<INSTALL_INTERFACE:include>)
target_compile_definitions(trackgym_transport PRIVATE
  TRACKGYM_SOURCE_DEPLOY_DIR="${TRACKGYM_SOURCE_DEPLOY_DIR}")
target_link_libraries(trackgym_transport PUBLIC trackgym_core trackgym_idl fastrtps fastcdr
  PRIVATE zstd::libzstd_shared)
set_target_properties(trackgym_transport PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME transport)
trackgym_strict_warnings(trackgym_transport)
install(TARGETS trackgym_transport EXPORT TrackGymServicesTargets ARCHIVE DESTINATION lib)
install(DIRECTORY transport/include/ DESTINATION include)

install(FILES ${TRACKGYM_SOURCE_DEPLOY_DIR}/dds/trackgym_profiles.xml
        DESTINATION share/trackgym)
