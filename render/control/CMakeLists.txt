# hl_control: the contract between renderer and input daemon (vocabulary, state, protocol,
# socket server and client). No GL, no devices, nothing else of the project.
add_library(hl_control
  vocabulary.cpp
  assignment.cpp
  control_state.cpp
  protocol.cpp
  line_reader.cpp
  rate_limiter.cpp
  peer_policy.cpp
  socket_path.cpp
  unix_address.cpp
  monotonic_clock.cpp
  unique_fd.cpp
  server.cpp
  client.cpp)
target_include_directories(hl_control PUBLIC ${PROJECT_SOURCE_DIR}/render)
target_link_libraries(hl_control PUBLIC spdlog::spdlog)

# hl_toml: the one TOML reader of both programs (scene, style and settings files; inputd.toml)
# and SourceError, the error of every config and data file: file, line, field, message.
add_library(hl_toml STATIC util/toml_reader.cpp util/source_error.cpp)
target_include_directories(hl_toml PUBLIC ${PROJECT_SOURCE_DIR}/render)
target_link_libraries(hl_toml PUBLIC PkgConfig::TOMLPP glm::glm)

# A room of kiosks over MQTT: render/control/room/.
add_subdirectory(room)

# hl_ctl: the `hatchlight ctl` subcommand, linked into the hatchlight executable.
add_library(hl_ctl ${PROJECT_SOURCE_DIR}/render/app/ctl_command.cpp
                   ${PROJECT_SOURCE_DIR}/render/app/ctl_room_command.cpp)
target_link_libraries(hl_ctl PUBLIC hl_control hl_room hl_room_link hl_toml CLI11::CLI11)
