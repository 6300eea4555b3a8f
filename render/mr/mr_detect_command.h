#pragma once
#include <string>

#include <CLI/CLI.hpp>

#include "mr/shadow_detection.h"

namespace hatchlight::mr {

// `hatchlight mr-detect --image I --estimate M --out MASK.png [--scale-out rho.json]`: the
// detection and protection steps of mixed reality on a still photo.
void add_mr_detect_command(CLI::App& app);

// The JSON --scale-out writes: ρ per channel and the pixel counts it came from.
std::string encode_scale_json(const ShadowDetection& detection);

}  // namespace hatchlight::mr
