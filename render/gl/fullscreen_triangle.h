#pragma once
// Draws one screen-covering triangle for full-screen passes (fullscreen.vert needs no
// vertex data; GLES 3.0 still wants a vertex array bound).
#include "gl/objects.h"

namespace hatchlight::gl {

class FullscreenTriangle {
 public:
  FullscreenTriangle() : vertex_array_(VertexArray::create()) {}
  void draw() const {
    glBindVertexArray(vertex_array_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
  }

 private:
  VertexArray vertex_array_;
};

}  // namespace hatchlight::gl
