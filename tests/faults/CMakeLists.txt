# Fault injection: crashed and restarted neighbours, a technique that fails to build, a burst
# of input far faster than the renderer's rate limit, a heavy scene reloaded, a model scene
# reloaded.
foreach(fault daemon_restart renderer_restart config_reload shader_failure display_lost
              burst_final_state heavy_scene_reload scene_at_run_time model_scene_reload)
  add_test(NAME fault_${fault}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${fault}.sh $<TARGET_FILE:hatchlight>
                   $<TARGET_FILE:hatchlight-inputd> ${PROJECT_SOURCE_DIR})
  set_tests_properties(fault_${fault} PROPERTIES LABELS "e2e;faults" TIMEOUT 120)
endforeach()
# A 418 600-triangle import: about 12 s here, more under ASan.
set_tests_properties(fault_model_scene_reload PROPERTIES TIMEOUT 240)

# hatchlight_fault_with_tool(FAULT TOOL TIMEOUT_S): tests/faults/FAULT.sh run with a helper
# program of its own (tests/faults/TOOL.cpp) as its fourth argument.
function(hatchlight_fault_with_tool fault tool timeout_s)
  add_executable(${tool} ${tool}.cpp)
  add_test(NAME fault_${fault}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${fault}.sh $<TARGET_FILE:hatchlight>
                   $<TARGET_FILE:hatchlight-inputd> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:${tool}>)
  set_tests_properties(fault_${fault} PROPERTIES LABELS "e2e;faults" TIMEOUT ${timeout_s})
endfunction()

# NaN, Inf and out-of-range values sent raw to a running renderer (ctl would refuse them).
hatchlight_fault_with_tool(control_rejects_bad_values raw_control_lines 120)
# Hostile load on the control socket: slow readers, non-readers and idle connections holding
# every slot (issue 20). Memory within 1.5 x the idle kiosk's; nobody locked out.
hatchlight_fault_with_tool(control_under_load control_load 60)

# Label asan-render: the reloads .ci/run repeats under ASan + UBSan (the reasons are there).
set_property(TEST fault_heavy_scene_reload fault_model_scene_reload
             APPEND PROPERTY LABELS asan-render)

# The programs load this build's modules (cmake/HatchlightTesting.cmake).
hatchlight_tests_use_built_modules()
