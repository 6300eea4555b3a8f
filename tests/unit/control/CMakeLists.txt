hatchlight_add_gtest(control_protocol_test SOURCES protocol_test.cpp LIBS hl_transport)
hatchlight_add_gtest(control_state_test SOURCES control_state_test.cpp LIBS hl_transport)
hatchlight_add_gtest(control_transport_logic_test SOURCES transport_logic_test.cpp LIBS hl_transport)
hatchlight_add_gtest(control_server_client_test SOURCES server_client_test.cpp LIBS hl_transport)
hatchlight_add_gtest(control_ctl_command_test SOURCES ctl_command_test.cpp LIBS hl_ctl)
hatchlight_add_gtest(control_room_test
  SOURCES room/room_topics_test.cpp room/room_payload_test.cpp room/update_order_test.cpp
          room/mqtt_settings_test.cpp
  LIBS hl_room)
hatchlight_add_gtest(control_toml_reader_test SOURCES toml_reader_test.cpp LIBS hl_toml)
hatchlight_add_gtest(control_input_file_test SOURCES input_file_test.cpp LIBS hl_util)
hatchlight_add_gtest(control_logging_test SOURCES logging_test.cpp LIBS hl_logging)
# A child that misbehaves on request, for the isolated model import's tests.
add_executable(child_process_helper child_process_helper.cpp)
target_link_libraries(child_process_helper PRIVATE hl_util)
hatchlight_add_gtest(control_child_process_test SOURCES child_process_test.cpp LIBS hl_util)
target_compile_definitions(control_child_process_test PRIVATE
  CHILD_PROCESS_HELPER="$<TARGET_FILE:child_process_helper>")
add_dependencies(control_child_process_test child_process_helper)
