#pragma once
// The scene's meshes on the GPU: one vertex array per object, uploaded once at load.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "gl/objects.h"
#include "gl/program.h"
#include "scene/scene.h"

namespace hatchlight::view {

// Attribute locations every scene shader declares.
inline constexpr GLuint kPositionAttribute = 0;
inline constexpr GLuint kNormalAttribute = 1;
inline constexpr GLuint kHatchUvAttribute = 2;

enum class DrawSet { All, Casters, Receivers };

// What a pass may need to know of the object it is about to draw.
struct DrawnObject {
  glm::mat4 model{1.0f};
  bool casts_shadow = true;
  bool receives_shadow = true;
  int index = 0;                               // position in the scene's object list
  scene::Sprite sprite = scene::Sprite::None;  // alpha-tested billboard shape (sprite_alpha.glsl)
  glm::vec2 sprite_hatch_per_uv{1.0f};
  GLuint sprite_texture = 0;  // Sprite::Picture: its alpha (R8, NEAREST), on texture unit 0
};

// Sets sprite_alpha.glsl's uniforms for `object` (passes that draw scene geometry) and binds a
// picture sprite's texture to unit 0, which those passes leave to it.
void set_sprite_uniforms(const gl::Program& program, const DrawnObject& object);

class GpuScene {
 public:
  explicit GpuScene(const scene::Scene& scene);

  // Draws the objects of `set`; `bind_object(const DrawnObject&)` is called before each so
  // the caller sets per-object uniforms.
  template <typename BindObject>
  void draw(DrawSet set, BindObject&& bind_object) const {
    for (const GpuMesh& mesh : meshes_) {
      if ((set == DrawSet::Casters && !mesh.object.casts_shadow) ||
          (set == DrawSet::Receivers && !mesh.object.receives_shadow)) {
        continue;
      }
      bind_object(mesh.object);
      // Shadow casters draw a model's coarser caster mesh where it has one.
      const MeshBuffers& buffers =
          set == DrawSet::Casters && mesh.caster ? *mesh.caster : mesh.drawn;
      glBindVertexArray(buffers.vertex_array.get());
      glDrawElements(GL_TRIANGLES, buffers.index_count, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
  }

  size_t triangle_count() const;  // drawn (the G-buffer's)

 private:
  struct MeshBuffers {
    gl::VertexArray vertex_array;
    gl::Buffer vertices;
    gl::Buffer indices;
    GLsizei index_count = 0;
  };
  static MeshBuffers upload(const scene::Mesh& mesh);
  struct GpuMesh {
    MeshBuffers drawn;
    std::optional<MeshBuffers> caster;  // an imported model's (scene::SceneObject::caster_mesh)
    gl::Texture sprite_texture;
    DrawnObject object;
  };
  std::vector<GpuMesh> meshes_;
};

}  // namespace hatchlight::view
