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
