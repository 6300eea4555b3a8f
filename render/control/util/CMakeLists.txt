# hl_util: small pieces every layer may use: Result, file descriptors, the monotonic clock.
add_library(hl_util unique_fd.cpp monotonic_clock.cpp)
hatchlight_layer(hl_util)
