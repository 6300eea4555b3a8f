# The contract between the renderer and the input daemon, and what both programs share around
# it (docs/architecture.md). No GL, no devices, nothing else of the project.
add_subdirectory(util)
add_subdirectory(transport)
add_subdirectory(room)

# hl_control: the contract itself: the control vocabulary (keys, types, ranges, units), the
# state both sides hold, and the wire protocol's lines.
add_library(hl_control vocabulary.cpp assignment.cpp control_state.cpp protocol.cpp
                       scene_reference.cpp text_escape.cpp)
hatchlight_layer(hl_control)
target_link_libraries(hl_control PUBLIC hl_util)
