hatchlight_add_gtest(test_hid_input
  SOURCES
    test_report_descriptor.cpp
    test_report_decoder.cpp
    test_hid_recording.cpp
    test_recorded_devices.cpp
  LIBS hl_hid
  LABELS input)

if(HATCHLIGHT_HAVE_HIDAPI)
  hatchlight_add_gtest(test_hidapi_device
    SOURCES test_hidapi_device.cpp
    LIBS hl_hid
    LABELS input device)
endif()
