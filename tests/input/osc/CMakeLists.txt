# Show control over OSC: the pure commands, sender policy and [osc] always; the liblo codec and
# the daemon's UDP port on the loopback where liblo was found.
hatchlight_add_gtest(input_osc_test
                     SOURCES osc_commands_test.cpp osc_sender_policy_test.cpp osc_settings_test.cpp
                     LIBS hl_osc hl_inputd_core LABELS input)
if(HATCHLIGHT_HAVE_LIBLO)
  hatchlight_add_gtest(input_osc_loopback_test SOURCES osc_datagram_test.cpp osc_loopback_test.cpp
                       LIBS hl_inputd_core PkgConfig::LIBLO LABELS input)
  # Shares the temp-dir and serve-loop helpers of the control tests.
  target_include_directories(input_osc_loopback_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/control)
endif()
