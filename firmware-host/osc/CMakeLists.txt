# Show control over OSC: the commands (an OSC message checked against the control vocabulary),
# the sender allow-list and rate limit, and [osc] always; the datagram codec (liblo) and the
# UDP socket only where liblo was found.
add_library(hl_osc STATIC osc_message.cpp osc_commands.cpp osc_sender_policy.cpp
                          osc_settings.cpp)
hatchlight_layer(hl_osc)
target_link_libraries(hl_osc PUBLIC hl_control hl_transport hl_toml)

if(HATCHLIGHT_HAVE_LIBLO)
  target_sources(hl_osc PRIVATE osc_datagram.cpp osc_socket.cpp)
  target_link_libraries(hl_osc PRIVATE PkgConfig::LIBLO)
  target_compile_definitions(hl_osc PUBLIC HATCHLIGHT_HAVE_LIBLO=1)
endif()
