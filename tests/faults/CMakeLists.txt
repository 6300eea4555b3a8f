# Fault injection: crashed and restarted neighbours, a technique that fails to build.
foreach(fault daemon_restart renderer_restart config_reload shader_failure display_lost
              heavy_scene_reload)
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
