#pragma once
#include <cstdint>

namespace hatchlight::control {

// CLOCK_MONOTONIC in nanoseconds: the clock of every t_ns in the protocol.
std::uint64_t monotonic_ns();

}  // namespace hatchlight::control
