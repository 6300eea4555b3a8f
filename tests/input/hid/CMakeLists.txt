hatchlight_add_gtest(test_hid_input
  SOURCES
    report_descriptor_test.cpp
    report_decoder_test.cpp
    hid_recording_test.cpp
    recorded_devices_test.cpp
    sysfs_report_descriptor_test.cpp
    report_reader_thread_test.cpp
  LIBS hl_hid
  LABELS input)

if(HATCHLIGHT_HAVE_HIDAPI)
  hatchlight_add_gtest(test_hidapi_backend
    SOURCES hidapi_backend_test.cpp
    LIBS hl_hid
    LABELS input device)
endif()
