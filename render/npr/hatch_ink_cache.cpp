#include "npr/hatch_ink_cache.h"

#include <algorithm>

namespace hatchlight::npr {
namespace {

gl::Program ink_cache_program(bool outline) {
  return gl::Program::from_files("fullscreen.vert", "hatch_ink_cache.frag",
                                 outline ? "#define OUTLINE 1\n" : "#define OUTLINE 0\n");
}

}  // namespace

HatchInkCache::HatchInkCache() : outline_program_(ink_cache_program(true)) {}

void HatchInkCache::invalidate() {
  for (Entry& entry : entries_) {
    entry.asks = 0;
    entry.valid = false;
  }
}

GLuint HatchInkCache::texture_for(const view::GBufferInputs& gbuffer,
                                  const view::ScreenRect& surface_rect, const TamTextures& tam,
                                  GLuint outline_edges, std::uint64_t outline_version) {
  auto found = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& entry) {
    return entry.gbuffer_texture == gbuffer.gbuffer_texture;
  });
  if (found == entries_.end()) {
    entries_.emplace_back();
    entries_.back().gbuffer_texture = gbuffer.gbuffer_texture;
    found = entries_.end() - 1;
  }
  Entry& entry = *found;
  if (entry.valid &&
      (entry.tam != &tam || entry.rect != surface_rect || entry.outline_edges != outline_edges ||
       entry.outline_version != outline_version || entry.width_px != gbuffer.width_px ||
       entry.height_px != gbuffer.height_px)) {
    entry.valid = false;
    entry.asks = 0;
  }
  if (entry.valid) return entry.target.texture.get();
  if (++entry.asks < 2) return 0;
  if (entry.width_px != gbuffer.width_px || entry.height_px != gbuffer.height_px) {
    entry.target = gl::ColourTarget::create(GL_RGBA32UI, gbuffer.width_px, gbuffer.height_px,
                                            GL_NEAREST, "hatch ink cache");
    entry.width_px = gbuffer.width_px;
    entry.height_px = gbuffer.height_px;
  }
  entry.tam = &tam;
  entry.rect = surface_rect;
  entry.outline_edges = outline_edges;
  entry.outline_version = outline_version;
  fill(entry, gbuffer);
  entry.valid = true;
  return entry.target.texture.get();
}

void HatchInkCache::fill(Entry& entry, const view::GBufferInputs& gbuffer) {
  // Only the surfaces' bounds: the hatching reads the cache on surface pixels only, so what
  // the background pixels inside the bounds hold is never read.
  glBindFramebuffer(GL_FRAMEBUFFER, entry.target.framebuffer.get());
  glViewport(0, 0, gbuffer.width_px, gbuffer.height_px);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_SCISSOR_TEST);
  glScissor(entry.rect.x0, entry.rect.y0, entry.rect.width(), entry.rect.height());
  if (entry.outline_edges == 0 && program_.get() == 0) program_ = ink_cache_program(false);
  const gl::Program& program = entry.outline_edges != 0 ? outline_program_ : program_;
  program.use();
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D_ARRAY, entry.tam->array_texture());
  program.set("u_tam", 1);
  if (entry.outline_edges != 0) {
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, entry.outline_edges);
    program.set("u_outline_edges", 2);
  }
  view::bind_gbuffer_inputs(program, gbuffer, 3);
  fullscreen_.draw();
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace hatchlight::npr
