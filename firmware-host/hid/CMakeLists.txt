# HID input: descriptor parser, report decoder, hid-recorder reader, usage names, the
# report-to-input translation, the sysfs descriptor read and the reader thread always; the
# hidapi backend (enumeration, open, read) only where hidapi was found.
add_library(hl_hid STATIC
  descriptor_item_reader.cpp
  report_descriptor.cpp
  report_decoder.cpp
  hid_recording.cpp
  hid_usage_name.cpp
  hid_inputs.cpp
  sysfs_report_descriptor.cpp
  report_reader_thread.cpp
  decode_hid_command.cpp)
hatchlight_layer(hl_hid)
target_link_libraries(hl_hid PUBLIC hl_mapping CLI11::CLI11 hl_control Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json)

if(HATCHLIGHT_HAVE_HIDAPI)
  target_sources(hl_hid PRIVATE hidapi_backend.cpp)
  target_link_libraries(hl_hid PRIVATE PkgConfig::HIDAPI)
  target_compile_definitions(hl_hid PUBLIC HATCHLIGHT_HAVE_HIDAPI=1)
endif()
