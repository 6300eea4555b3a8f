# hl_room: a room of kiosks over MQTT, the pure part: topic names, payloads, the ordering rule
# and the [mqtt] settings section. No libmosquitto: it is tested without a broker.
add_library(hl_room room_topics.cpp room_payload.cpp update_order.cpp mqtt_settings.cpp)
hatchlight_layer(hl_room)
target_link_libraries(hl_room PUBLIC hl_control hl_toml)

# hl_room_link: the broker connection. With libmosquitto the real one; without, one whose
# constructor says that this build has no MQTT support.
if(HATCHLIGHT_HAVE_MOSQUITTO)
  add_library(hl_room_link mosquitto_link.cpp)
  hatchlight_layer(hl_room_link)
  target_link_libraries(hl_room_link PUBLIC hl_control PRIVATE PkgConfig::MOSQUITTO spdlog::spdlog)
else()
  add_library(hl_room_link mosquitto_link_absent.cpp)
  hatchlight_layer(hl_room_link)
  target_link_libraries(hl_room_link PUBLIC hl_control)
endif()
