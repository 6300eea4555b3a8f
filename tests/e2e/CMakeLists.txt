# The kiosk end to end: daemon → control socket → renderer → frames.
add_test(NAME e2e_sim_to_frame
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim_to_frame.sh $<TARGET_FILE:hatchlight>
                 $<TARGET_FILE:hatchlight-inputd> ${PROJECT_SOURCE_DIR})
# Alone (RUN_SERIAL): it bounds how long an input waits for its frame, which means nothing while
# other renderers share the cores.
set_tests_properties(e2e_sim_to_frame PROPERTIES LABELS e2e TIMEOUT 120 RUN_SERIAL TRUE)
# A sanitized build (preset asan) runs every frame several times slower: the script still
# measures and prints the wait, but bounds it only in an ordinary build.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set_tests_properties(e2e_sim_to_frame PROPERTIES ENVIRONMENT "HATCHLIGHT_SANITIZED_BUILD=1")
endif()

# A synthetic camera drives the light; frames stop and return (camera loss).
if(HATCHLIGHT_HAVE_CAMERA)
  add_test(NAME e2e_camera_to_light
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/camera_to_light.sh $<TARGET_FILE:hatchlight>
                   $<TARGET_FILE:hatchlight-inputd> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e_camera_to_light PROPERTIES LABELS e2e TIMEOUT 120)
endif()

# No camera plugin: the camera is absent with the reason, both programs run (issue 21).
if(HATCHLIGHT_HAVE_MR AND HATCHLIGHT_HAVE_CAMERA)
  add_test(NAME e2e_camera_plugin_absent
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/camera_plugin_absent.sh
                   $<TARGET_FILE:hatchlight> $<TARGET_FILE:hatchlight-inputd> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e_camera_plugin_absent PROPERTIES LABELS e2e TIMEOUT 60)
endif()

# mode=mixed over an image sequence through `hatchlight render` (its end: the last plate stays).
if(HATCHLIGHT_HAVE_MR AND HATCHLIGHT_HAVE_CAMERA)
  add_test(NAME e2e_mixed_render
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mixed_render.sh $<TARGET_FILE:hatchlight> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e_mixed_render PROPERTIES LABELS e2e TIMEOUT 120)
endif()
# technique=auto in the kiosk: pcf without a table, the chooser's pick after a bench and a reload.
add_test(NAME e2e_auto_technique
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/auto_technique.sh $<TARGET_FILE:hatchlight>
                 $<TARGET_FILE:hatchlight-inputd> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e_auto_technique PROPERTIES LABELS e2e TIMEOUT 300)
# Log lines as the journal receives them: priorities, no second timestamp, --log-level.
add_test(NAME e2e_journal_priorities
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/journal_priorities.sh $<TARGET_FILE:hatchlight>
                 $<TARGET_FILE:hatchlight-inputd> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e_journal_priorities PROPERTIES LABELS e2e TIMEOUT 60)
# --version of both programs, and the status fields a fleet reads (lines and --json).
add_test(NAME e2e_version_status
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/version_status.sh $<TARGET_FILE:hatchlight>
                 $<TARGET_FILE:hatchlight-inputd> ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(e2e_version_status PROPERTIES LABELS e2e TIMEOUT 60)
# Opening hours on a clock the test sets (the renderer's time zone): closed, woken, overridden.
add_test(NAME e2e_opening_hours
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/opening_hours.sh $<TARGET_FILE:hatchlight>
                 $<TARGET_FILE:hatchlight-inputd> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e_opening_hours PROPERTIES LABELS e2e TIMEOUT 180)
# hatchlight prepare (issue 14): models imported, repaired, cached and read back; bad model files
# refused with the scene's line by prepare and render.
add_test(NAME e2e_prepare_models
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/prepare_models.sh $<TARGET_FILE:hatchlight>)
set_tests_properties(e2e_prepare_models PROPERTIES LABELS e2e TIMEOUT 60)

# Label asan-render: the end-to-end runs .ci/run repeats under ASan + UBSan (reasons there).
set_property(TEST e2e_sim_to_frame e2e_prepare_models APPEND PROPERTY LABELS asan-render)

# The programs load this build's modules (cmake/HatchlightTesting.cmake).
hatchlight_tests_use_built_modules()
