#include "platform/display_transform.h"

#include <array>
#include <bit>

namespace hatchlight::platform {
namespace {

// a · b: b applied first.
PixelTurn times(const PixelTurn& a, const PixelTurn& b) {
  return {a.xx * b.xx + a.xy * b.yx, a.xx * b.xy + a.xy * b.yy, a.yx * b.xx + a.yy * b.yx,
          a.yx * b.xy + a.yy * b.yy};
}

constexpr PixelTurn kIdentity{1, 0, 0, 1};
constexpr PixelTurn kSwapLeftRight{-1, 0, 0, 1};
constexpr PixelTurn kSwapTopBottom{1, 0, 0, -1};

// Counter-clockwise with y up: (x, y) → (−y, x) for 90.
PixelTurn rotation(int degrees) {
  PixelTurn turn = kIdentity;
  for (int step = 0; step < degrees / 90; ++step) turn = times({0, -1, 1, 0}, turn);
  return turn;
}

PixelTurn mirror_turn(Mirror mirror) {
  switch (mirror) {
    case Mirror::Horizontal:
      return kSwapLeftRight;
    case Mirror::Vertical:
      return kSwapTopBottom;
    case Mirror::None:
      break;
  }
  return kIdentity;
}

// Picture → output: the turn, then the mirror of the scan-out.
PixelTurn picture_to_output(const DisplayTransform& transform) {
  return times(mirror_turn(transform.mirror), rotation(transform.rotation_deg));
}

bool same(const PixelTurn& a, const PixelTurn& b) {
  return a.xx == b.xx && a.xy == b.xy && a.yx == b.yx && a.yy == b.yy;
}

}  // namespace

bool is_rotation(std::int64_t degrees) {
  return degrees == 0 || degrees == 90 || degrees == 180 || degrees == 270;
}

std::optional<Mirror> parse_mirror(std::string_view name) {
  if (name == "none") return Mirror::None;
  if (name == "horizontal") return Mirror::Horizontal;
  if (name == "vertical") return Mirror::Vertical;
  return std::nullopt;
}

std::string_view mirror_name(Mirror mirror) {
  switch (mirror) {
    case Mirror::Horizontal:
      return "horizontal";
    case Mirror::Vertical:
      return "vertical";
    case Mirror::None:
      break;
  }
  return "none";
}

PixelSize picture_size(PixelSize output, const DisplayTransform& transform) {
  if (transform.swaps_sides()) return {output.height_px, output.width_px};
  return output;
}

PixelTurn output_to_picture(const DisplayTransform& transform) {
  const PixelTurn forward = picture_to_output(transform);
  return {forward.xx, forward.yx, forward.xy, forward.yy};  // a turn's inverse is its transpose
}

PixelPosition picture_pixel(const PixelTurn& turn, PixelSize output, PixelSize picture, int x,
                            int y) {
  const int centred_x = 2 * x + 1 - output.width_px;
  const int centred_y = 2 * y + 1 - output.height_px;
  return {(turn.xx * centred_x + turn.xy * centred_y + picture.width_px - 1) / 2,
          (turn.yx * centred_x + turn.yy * centred_y + picture.height_px - 1) / 2};
}

std::vector<std::uint8_t> turn_rgba(const std::vector<std::uint8_t>& picture, PixelSize picture_px,
                                    const DisplayTransform& transform) {
  if (transform.identity()) return picture;
  // The scan-out's size is the picture's turned back (a swap is its own inverse).
  const PixelSize output = picture_size(picture_px, transform);
  const PixelTurn turn = output_to_picture(transform);
  std::vector<std::uint8_t> shown(picture.size());
  for (int y = 0; y < output.height_px; ++y) {
    for (int x = 0; x < output.width_px; ++x) {
      const PixelPosition from = picture_pixel(turn, output, picture_px, x, y);
      const std::size_t source =
          (std::size_t(from.y) * std::size_t(picture_px.width_px) + std::size_t(from.x)) * 4;
      const std::size_t target =
          (std::size_t(y) * std::size_t(output.width_px) + std::size_t(x)) * 4;
      for (std::size_t c = 0; c < 4; ++c) shown[target + c] = picture[source + c];
    }
  }
  return shown;
}

std::optional<std::uint64_t> plane_rotation_value(const DisplayTransform& transform,
                                                  std::uint64_t supported) {
  const PixelTurn wanted = picture_to_output(transform);
  constexpr std::array<std::uint64_t, 4> kRotateBits{kDrmRotate0, kDrmRotate90, kDrmRotate180,
                                                     kDrmRotate270};
  // Of the spellings the plane lists, the one of fewest bits (rotate-180 rather than rotate-0 |
  // reflect-x | reflect-y), on a tie the smaller turn (rotate-0 | reflect-y, not rotate-180 |
  // reflect-x).
  std::optional<std::uint64_t> best;
  for (int quarter = 0; quarter < 4; ++quarter) {
    for (int reflect = 0; reflect < 4; ++reflect) {
      const bool reflect_x = (reflect & 1) != 0, reflect_y = (reflect & 2) != 0;
      const std::uint64_t value = kRotateBits[std::size_t(quarter)] |
                                  (reflect_x ? kDrmReflectX : 0) | (reflect_y ? kDrmReflectY : 0);
      if ((value & ~supported) != 0) continue;
      if (best && std::popcount(*best) <= std::popcount(value)) continue;
      // DRM reflects first, then rotates.
      const PixelTurn reflection =
          times(reflect_x ? kSwapLeftRight : kIdentity, reflect_y ? kSwapTopBottom : kIdentity);
      if (same(times(rotation(90 * quarter), reflection), wanted)) best = value;
    }
  }
  return best;
}

}  // namespace hatchlight::platform
