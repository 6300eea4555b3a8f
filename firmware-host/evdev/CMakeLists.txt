# evdev input, for devices the kernel already claims: the event-to-input translation (pure)
# and the /dev/input/event* reader (kernel headers only, always on Linux).
add_library(hl_evdev STATIC evdev_inputs.cpp evdev_node.cpp)
hatchlight_layer(hl_evdev)
target_link_libraries(hl_evdev PUBLIC hl_mapping hl_control)
