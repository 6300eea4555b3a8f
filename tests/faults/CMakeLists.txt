# Fault injection: crashed and restarted neighbours, a technique that fails to build, a burst
# of input far faster than the renderer's rate limit, a heavy scene reloaded.
foreach(fault daemon_restart renderer_restart config_reload shader_failure display_lost
              burst_final_state heavy_scene_reload)
  add_test(NAME fault_${fault}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${fault}.sh $<TARGET_FILE:hatchlight>
                   $<TARGET_FILE:hatchlight-inputd> ${PROJECT_SOURCE_DIR})
  set_tests_properties(fault_${fault} PROPERTIES LABELS "e2e;faults" TIMEOUT 120)
endforeach()

# NaN, Inf and out-of-range values sent raw to a running renderer (ctl would refuse them).
add_executable(raw_control_lines raw_control_lines.cpp)
add_test(NAME fault_control_rejects_bad_values
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/control_rejects_bad_values.sh
                 $<TARGET_FILE:hatchlight> $<TARGET_FILE:hatchlight-inputd> ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:raw_control_lines>)
set_tests_properties(fault_control_rejects_bad_values PROPERTIES LABELS "e2e;faults" TIMEOUT 120)

# Hostile load on the control socket: slow readers, non-readers and idle connections holding
# every slot (issue 20). Memory within 1.5 x the idle kiosk's; nobody locked out.
add_executable(control_load control_load.cpp)
add_test(NAME fault_control_under_load
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/control_under_load.sh
                 $<TARGET_FILE:hatchlight> $<TARGET_FILE:hatchlight-inputd> ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:control_load>)
set_tests_properties(fault_control_under_load PROPERTIES LABELS "e2e;faults" TIMEOUT 60)
