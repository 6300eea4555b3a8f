# HID input: descriptor parser, report decoder, hid-recorder reader, usage names and the
# report-to-input translation always; the hidraw node reader needs only kernel headers; the
# hidapi backend only where hidapi was found.
add_library(hl_hid STATIC
  descriptor_item_reader.cpp
  report_descriptor.cpp
  report_decoder.cpp
  hid_recording.cpp
  hid_usage_name.cpp
  hid_inputs.cpp
  hidraw_node.cpp
  decode_hid_command.cpp)
hatchlight_layer(hl_hid)
target_link_libraries(hl_hid PUBLIC hl_mapping CLI11::CLI11 hl_control PRIVATE nlohmann_json::nlohmann_json)

if(HATCHLIGHT_HAVE_HIDAPI)
  target_sources(hl_hid PRIVATE hidapi_device.cpp)
  target_link_libraries(hl_hid PRIVATE PkgConfig::HIDAPI)
  target_compile_definitions(hl_hid PUBLIC HATCHLIGHT_HAVE_HIDAPI=1)
endif()
