#pragma once
// A slide projector (gobo light): it throws an image onto the scene through a pinhole,
// lightening what faces it inside its frustum. Projective texture coordinates are taken only
// in front of it (clip w > 0): dividing by a negative w would mirror the slide onto whatever
// lies behind the projector. It casts no shadow of its own (the scene's light does).
#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "scene/picture_file.h"

namespace hatchlight::scene {

struct Projector {
  glm::vec3 position_m{0.0f, 2.0f, 3.0f};
  glm::vec3 target_m{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y_deg = 30.0f;
  float aspect = 1.0f;          // slide width / height
  std::string gobo = "window";  // scene/gobo.h names the slides, or a PNG file's path ...
  std::shared_ptr<const Picture> gobo_picture;  // ... whose luminance is then the slide
  float intensity = 0.6f;  // tone added where the slide is clear and the surface faces it

  glm::mat4 view_projection() const;
};

// The slide coordinates ([0,1]^2) that reach `point_m`, or none when it is behind the
// projector or outside its frustum. (shaders/projector.glsl does the same per pixel.)
std::optional<glm::vec2> projector_uv(const Projector& projector, const glm::vec3& point_m);

}  // namespace hatchlight::scene
