#include "view/gpu_scene.h"

#include <cstddef>

namespace hatchlight::view {

GpuScene::GpuScene(const scene::Scene& scene) {
  for (const scene::SceneObject& object : scene.objects) {
    GpuMesh mesh;
    mesh.vertex_array = gl::VertexArray::create();
    mesh.vertices = gl::Buffer::create();
    mesh.indices = gl::Buffer::create();
    mesh.index_count = GLsizei(object.mesh.indices.size());
    mesh.object = {object.model,        object.casts_shadow, object.receives_shadow,
                   int(meshes_.size()), object.sprite,       object.sprite_hatch_per_uv};
    glBindVertexArray(mesh.vertex_array.get());
    glBindBuffer(GL_ARRAY_BUFFER, mesh.vertices.get());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(object.mesh.vertices.size() * sizeof(scene::Vertex)),
                 object.mesh.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.get());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(object.mesh.indices.size() * sizeof(uint32_t)),
                 object.mesh.indices.data(), GL_STATIC_DRAW);
    auto attribute = [](GLuint location, GLint size, size_t offset) {
      glEnableVertexAttribArray(location);
      glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(scene::Vertex),
                            reinterpret_cast<const void*>(offset));
    };
    attribute(kPositionAttribute, 3, offsetof(scene::Vertex, position_m));
    attribute(kNormalAttribute, 3, offsetof(scene::Vertex, normal));
    attribute(kHatchUvAttribute, 2, offsetof(scene::Vertex, hatch_uv));
    glBindVertexArray(0);
    meshes_.push_back(std::move(mesh));
  }
}

void set_sprite_uniforms(const gl::Program& program, const DrawnObject& object) {
  program.set("u_sprite", int(object.sprite));
  program.set("u_sprite_hatch_per_uv", object.sprite_hatch_per_uv);
}

size_t GpuScene::triangle_count() const {
  size_t total = 0;
  for (const GpuMesh& mesh : meshes_) total += size_t(mesh.index_count) / 3;
  return total;
}

}  // namespace hatchlight::view
