#pragma once
// GL's default pipeline state, restored after a pass was abandoned midway (a shader that
// failed to build throws between a pass's set-up and its tear-down): every test off, every
// write on, no program or sampler bound. Passes set what they rely on; this only undoes what
// an abandoned pass left enabled.
namespace hatchlight::gl {

void reset_pipeline_state();

}  // namespace hatchlight::gl
