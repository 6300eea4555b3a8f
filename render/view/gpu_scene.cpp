#include "view/gpu_scene.h"

#include <cstddef>

namespace hatchlight::view {

GpuScene::MeshBuffers GpuScene::upload(const scene::Mesh& mesh) {
  MeshBuffers buffers;
  buffers.vertex_array = gl::VertexArray::create();
  buffers.vertices = gl::Buffer::create();
  buffers.indices = gl::Buffer::create();
  buffers.index_count = GLsizei(mesh.indices.size());
  glBindVertexArray(buffers.vertex_array.get());
  glBindBuffer(GL_ARRAY_BUFFER, buffers.vertices.get());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(scene::Vertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers.indices.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  auto attribute = [](GLuint location, GLint size, size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(scene::Vertex),
                          reinterpret_cast<const void*>(offset));
  };
  attribute(kPositionAttribute, 3, offsetof(scene::Vertex, position_m));
  attribute(kNormalAttribute, 3, offsetof(scene::Vertex, normal));
  attribute(kHatchUvAttribute, 2, offsetof(scene::Vertex, hatch_uv));
  glBindVertexArray(0);
  return buffers;
}

GpuScene::GpuScene(const scene::Scene& scene) {
  for (const scene::SceneObject& object : scene.objects) {
    GpuMesh mesh;
    mesh.drawn = upload(object.mesh);
    if (object.caster_mesh) mesh.caster = upload(*object.caster_mesh);
    mesh.object = {object.model,        object.casts_shadow, object.receives_shadow,
                   int(meshes_.size()), object.sprite,       object.sprite_hatch_per_uv};
    meshes_.push_back(std::move(mesh));
  }
}

void set_sprite_uniforms(const gl::Program& program, const DrawnObject& object) {
  program.set("u_sprite", int(object.sprite));
  program.set("u_sprite_hatch_per_uv", object.sprite_hatch_per_uv);
}

size_t GpuScene::triangle_count() const {
  size_t total = 0;
  for (const GpuMesh& mesh : meshes_) total += size_t(mesh.drawn.index_count) / 3;
  return total;
}

}  // namespace hatchlight::view
