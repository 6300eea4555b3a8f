# A room of kiosks through a real, private Mosquitto broker (started by the test on a free
# loopback port): three renderers follow one daemon, survive the broker's restart, report
# status, reject bad payloads. Needs libmosquitto at build time; without the `mosquitto`
# binary the test reports itself skipped. room_of_kiosks runs alone (RUN_SERIAL): its three
# renderers would otherwise load the machine under the timing-sensitive e2e tests that
# `ctest -j` runs beside it.
if(HATCHLIGHT_HAVE_MOSQUITTO)
  add_executable(room_publish_raw publish_raw.cpp)
  target_link_libraries(room_publish_raw PRIVATE hl_room_link hl_transport)
  add_test(NAME room_of_kiosks
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/room_of_kiosks.sh $<TARGET_FILE:hatchlight>
                   $<TARGET_FILE:hatchlight-inputd> $<TARGET_FILE:room_publish_raw> ${PROJECT_SOURCE_DIR})
  set_tests_properties(room_of_kiosks PROPERTIES LABELS "e2e;room" TIMEOUT 240 SKIP_RETURN_CODE 77
                        RUN_SERIAL TRUE)
  hatchlight_add_gtest(room_mosquitto_link_test SOURCES mosquitto_link_test.cpp
                       LIBS hl_room_link hl_transport LABELS room)
  # The daemon's publisher: a burst is paced and ends in its final state.
  hatchlight_add_gtest(room_publisher_test SOURCES room_publisher_test.cpp LIBS hl_inputd_core
                       LABELS room)
endif()
if(HATCHLIGHT_HAVE_MOSQUITTO)
  add_test(NAME room_security
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/room_security.sh $<TARGET_FILE:hatchlight>
                   $<TARGET_FILE:hatchlight-inputd> $<TARGET_FILE:room_publish_raw> ${PROJECT_SOURCE_DIR})
  set_tests_properties(room_security PROPERTIES LABELS "e2e;room" TIMEOUT 180 SKIP_RETURN_CODE 77)
endif()

# The programs load this build's modules (cmake/HatchlightTesting.cmake).
hatchlight_tests_use_built_modules()
