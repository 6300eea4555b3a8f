#include "view/gpu_scene.h"

#include "gl/texture_parameters.h"

#include <cstddef>

namespace hatchlight::view {
namespace {

// NEAREST: the alpha test cuts at texel edges, exactly where the reference does
// (scene::picture_covers).
gl::Texture make_sprite_texture(const scene::Picture& picture) {
  gl::Texture texture = gl::clamped_texture(GL_R8, picture.width_px, picture.height_px, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, picture.width_px, picture.height_px, GL_RED,
                  GL_UNSIGNED_BYTE, picture.texels.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

}  // namespace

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
    if (object.sprite == scene::Sprite::Picture && object.sprite_picture) {
      mesh.sprite_texture = make_sprite_texture(*object.sprite_picture);
      mesh.object.sprite_texture = mesh.sprite_texture.get();
    }
    meshes_.push_back(std::move(mesh));
  }
}

void set_sprite_uniforms(const gl::Program& program, const DrawnObject& object) {
  program.set("u_sprite", int(object.sprite));
  program.set("u_sprite_hatch_per_uv", object.sprite_hatch_per_uv);
  if (object.sprite_texture != 0) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, object.sprite_texture);
    program.set("u_sprite_picture", 0);
  }
}

size_t GpuScene::triangle_count() const {
  size_t total = 0;
  for (const GpuMesh& mesh : meshes_) total += size_t(mesh.drawn.index_count) / 3;
  return total;
}

}  // namespace hatchlight::view
