#pragma once
// How the picture is turned onto the screen: rotation and mirror (portrait kiosks, ceiling
// mounts, rear projection). Pure: the sizes, the pixel map the last pass and its CPU twin use,
// and whether a KMS plane's `rotation` property can do it instead.
//
// rotation = 90 turns the picture 90° counter-clockwise on the scan-out, as DRM_MODE_ROTATE_90
// does: a screen hung turned 90° clockwise shows it upright. With 90 or 270 the picture is drawn
// at the scan-out's height × width (a portrait picture on a landscape mode), so the camera's
// aspect follows. The mirror is of the scan-out, after the turn: `horizontal` swaps left and
// right of what the screen would show unmirrored (rear projection), `vertical` top and bottom.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hatchlight::platform {

enum class Mirror { None, Horizontal, Vertical };

struct DisplayTransform {
  int rotation_deg = 0;  // 0, 90, 180 or 270, counter-clockwise
  Mirror mirror = Mirror::None;

  bool identity() const { return rotation_deg == 0 && mirror == Mirror::None; }
  bool swaps_sides() const { return rotation_deg == 90 || rotation_deg == 270; }
  bool operator==(const DisplayTransform&) const = default;
};

// What error messages list as the allowed values.
inline constexpr std::string_view kRotationChoices = "0, 90, 180 or 270";
inline constexpr std::string_view kMirrorChoices = "none, horizontal or vertical";

bool is_rotation(std::int64_t degrees);
std::optional<Mirror> parse_mirror(std::string_view name);
std::string_view mirror_name(Mirror mirror);

struct PixelSize {
  int width_px = 0;
  int height_px = 0;
  bool operator==(const PixelSize&) const = default;
};

// The picture's size for a scan-out of `output`: its sides swapped for 90 and 270.
PixelSize picture_size(PixelSize output, const DisplayTransform& transform);

// Where an output pixel's colour comes from: an integer 2×2 matrix from the output's centre to
// the picture's, in pixels doubled (so centres are whole), x right and y up as GL rows are.
struct PixelTurn {
  int xx, xy, yx, yy;  // picture = (xx·x + xy·y, yx·x + yy·y)
};
PixelTurn output_to_picture(const DisplayTransform& transform);

// The picture pixel an output pixel (x, y) shows; rows bottom to top.
struct PixelPosition {
  int x, y;
};
PixelPosition picture_pixel(const PixelTurn& turn, PixelSize output, PixelSize picture, int x,
                            int y);

// The scan-out of an RGBA picture (rows bottom to top, as GL reads them): what the last pass
// draws, on the CPU, for a read-back of a screen whose turn the GPU or the plane did.
std::vector<std::uint8_t> turn_rgba(const std::vector<std::uint8_t>& picture, PixelSize picture_px,
                                    const DisplayTransform& transform);

// The DRM plane `rotation` property's bits (include/uapi/drm/drm_mode.h). DRM reflects before it
// rotates; REFLECT_X swaps left and right.
inline constexpr std::uint64_t kDrmRotate0 = 1u << 0;
inline constexpr std::uint64_t kDrmRotate90 = 1u << 1;
inline constexpr std::uint64_t kDrmRotate180 = 1u << 2;
inline constexpr std::uint64_t kDrmRotate270 = 1u << 3;
inline constexpr std::uint64_t kDrmReflectX = 1u << 4;
inline constexpr std::uint64_t kDrmReflectY = 1u << 5;

// The property value that shows `transform`, made only of bits in `supported` (the OR of 1 <<
// each of the property's enum values); nullopt when the plane cannot, and the last pass turns.
// Each turn has two spellings (rotate-180 = reflect-x | reflect-y); either is taken.
std::optional<std::uint64_t> plane_rotation_value(const DisplayTransform& transform,
                                                  std::uint64_t supported);

}  // namespace hatchlight::platform
