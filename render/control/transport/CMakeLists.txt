# hl_transport: the contract's local transport: the renderer's control socket server (peer
# policy, admission and idle timeout, rate limit, line framing, bounded output, graceful
# closes) and the client the daemon and `hatchlight ctl` use.
add_library(hl_transport line_reader.cpp rate_limiter.cpp peer_policy.cpp admission.cpp
                         output_queue.cpp lingering_closes.cpp socket_path.cpp unix_address.cpp
                         server.cpp client.cpp)
hatchlight_layer(hl_transport)
target_link_libraries(hl_transport PUBLIC hl_control hl_util spdlog::spdlog)
