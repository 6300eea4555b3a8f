# hl_util: small pieces every layer may use: Result, file descriptors, the monotonic clock, and
# SourceError, the error of every config and data file (file, line, field, message), and
# read_input_file, the one way those files are opened (kind and size checked).
# child_process: untrusted work (a model's import) in a child process under limits.
add_library(hl_util unique_fd.cpp monotonic_clock.cpp source_error.cpp input_file.cpp
            child_process.cpp)
hatchlight_layer(hl_util)

# hl_toml: the one TOML reader of both programs (scene, style and settings files; inputd.toml).
add_library(hl_toml STATIC toml_reader.cpp)
hatchlight_layer(hl_toml)
target_link_libraries(hl_toml PUBLIC hl_util PkgConfig::TOMLPP glm::glm)

# hl_logging: both programs' log setup (journal priorities under systemd, --log-level).
add_library(hl_logging STATIC logging.cpp)
hatchlight_layer(hl_logging)
target_link_libraries(hl_logging PUBLIC CLI11::CLI11 spdlog::spdlog)

# hl_service_notifier: sd_notify readiness, reload and watchdog for both programs' services.
add_library(hl_service_notifier STATIC service_notifier.cpp)
hatchlight_layer(hl_service_notifier)
target_link_libraries(hl_service_notifier PRIVATE hl_util)
if(HATCHLIGHT_HAVE_SYSTEMD)
  target_compile_definitions(hl_service_notifier PRIVATE HATCHLIGHT_HAVE_SYSTEMD)
  target_link_libraries(hl_service_notifier PRIVATE PkgConfig::SYSTEMD)
endif()

# hl_build_version: what this build is (version, git description, features), for both programs'
# --version, ctl status and the room's status. The header is rewritten at every build when the
# checkout's description changes (cmake/WriteBuildVersion.cmake).
set(build_version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/build_version_info.h)
add_custom_target(hl_build_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${build_version_header} -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildVersion.cmake
  BYPRODUCTS ${build_version_header}
  COMMENT "Build description (git describe)")
add_library(hl_build_version STATIC build_version.cpp)
hatchlight_layer(hl_build_version)
add_dependencies(hl_build_version hl_build_version_info)
target_include_directories(hl_build_version PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
hatchlight_feature_list(build_features)
target_compile_definitions(hl_build_version PRIVATE HATCHLIGHT_PROJECT_VERSION="${PROJECT_VERSION}"
                           HATCHLIGHT_BUILD_FEATURES="${build_features}")
