#include "app/viewer/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace voussoir::viewer {

void Camera2D::fit(glm::dvec2 lo, glm::dvec2 hi, int width, int height, double margin) {
  center = 0.5 * (lo + hi);
  const glm::dvec2 size = glm::max(hi - lo, glm::dvec2(1e-9));
  const double usable = 1.0 - 2.0 * margin;
  pixels_per_unit = std::min(width * usable / size.x, height * usable / size.y);
}

glm::mat4 Camera2D::view_projection(int width, int height) const {
  const double half_w = 0.5 * width / pixels_per_unit, half_h = 0.5 * height / pixels_per_unit;
  return glm::mat4(glm::ortho(center.x - half_w, center.x + half_w, center.y - half_h, center.y + half_h, -1e6, 1e6));
}

glm::dvec2 Camera2D::screen_to_world(glm::dvec2 pixel, int width, int height) const {
  return {center.x + (pixel.x - 0.5 * width) / pixels_per_unit, center.y - (pixel.y - 0.5 * height) / pixels_per_unit};
}

glm::dvec2 Camera2D::world_to_screen(glm::dvec2 world, int width, int height) const {
  return {0.5 * width + (world.x - center.x) * pixels_per_unit, 0.5 * height - (world.y - center.y) * pixels_per_unit};
}

void Camera2D::pan(glm::dvec2 pixel_delta) {
  center.x -= pixel_delta.x / pixels_per_unit;
  center.y += pixel_delta.y / pixels_per_unit;
}

void Camera2D::zoom_at(glm::dvec2 pixel, double factor, int width, int height) {
  const glm::dvec2 before = screen_to_world(pixel, width, height);
  pixels_per_unit = std::clamp(pixels_per_unit * factor, 1e-6, 1e12);
  const glm::dvec2 after = screen_to_world(pixel, width, height);
  center += before - after;
}

void CameraOrbit::fit(glm::dvec3 lo, glm::dvec3 hi, double aspect) {
  target = 0.5 * (lo + hi);
  const double radius = std::max(0.5 * glm::length(hi - lo), 1e-9);
  const double half_fov = 0.5 * std::min(fov_y, 2 * std::atan(std::tan(0.5 * fov_y) * aspect));
  distance = radius / std::sin(half_fov);
}

glm::dvec3 CameraOrbit::eye() const {
  return target + distance * glm::dvec3(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
}

glm::mat4 CameraOrbit::view() const { return glm::mat4(glm::lookAt(eye(), target, glm::dvec3(0, 0, 1))); }

glm::mat4 CameraOrbit::projection(double aspect) const {
  return glm::mat4(glm::perspective(fov_y, std::max(aspect, 1e-6), distance * 0.01, distance * 100.0));
}

void CameraOrbit::orbit(glm::dvec2 pixel_delta) {
  yaw -= 0.01 * pixel_delta.x;
  pitch = std::clamp(pitch + 0.01 * pixel_delta.y, -1.55, 1.55);
}

void CameraOrbit::pan(glm::dvec2 pixel_delta, int height) {
  const glm::dvec3 forward = glm::normalize(target - eye());
  const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 0, 1)));
  const glm::dvec3 up = glm::cross(right, forward);
  const double units_per_pixel = 2 * distance * std::tan(0.5 * fov_y) / std::max(height, 1);
  target += units_per_pixel * (-pixel_delta.x * right + pixel_delta.y * up);
}

void CameraOrbit::zoom(double factor) { distance = std::clamp(distance / factor, 1e-6, 1e9); }

glm::dvec3 CameraOrbit::world_to_screen(glm::dvec3 world, int width, int height) const {
  const glm::dmat4 clip_from_world = glm::dmat4(projection(double(width) / height)) * glm::dmat4(view());
  const glm::dvec4 clip = clip_from_world * glm::dvec4(world, 1.0);
  if (clip.w <= 0) return {0, 0, 2};
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {(ndc.x + 1) * 0.5 * width, (1 - ndc.y) * 0.5 * height, ndc.z};
}

namespace {

// The shift (pixels, + down) and the shrink factor (<= 1) that put the rows
// [y0, y1] between the reserved rows with a 2 % margin.
struct RowFix {
  double shift = 0, shrink = 1;
};

RowFix row_fix(double y0, double y1, int height, ReservedRows rows) {
  const double margin = 0.02 * height, lo = rows.top + margin, hi = height - rows.bottom - margin;
  RowFix fix;
  if (hi <= lo) return fix;  // no room at all: the fit stays
  if (y1 - y0 > hi - lo) fix.shrink = (hi - lo) / (y1 - y0);
  const double centre = 0.5 * (y0 + y1), half = 0.5 * (y1 - y0) * fix.shrink;
  if (centre - half < lo) fix.shift = lo - (centre - half);
  else if (centre + half > hi) fix.shift = hi - (centre + half);
  return fix;
}

}  // namespace

void keep_clear_of_rows(Camera2D& camera, glm::dvec2 lo, glm::dvec2 hi, int width, int height, ReservedRows rows) {
  if (rows.top <= 0 && rows.bottom <= 0) return;
  const double y0 = camera.world_to_screen(hi, width, height).y, y1 = camera.world_to_screen(lo, width, height).y;
  const RowFix fix = row_fix(y0, y1, height, rows);
  if (fix.shrink < 1) camera.zoom_at(camera.world_to_screen(0.5 * (lo + hi), width, height), fix.shrink, width, height);
  camera.pan({0, fix.shift});
}

void keep_clear_of_rows(CameraOrbit& camera, glm::dvec3 lo, glm::dvec3 hi, int width, int height, ReservedRows rows) {
  if (rows.top <= 0 && rows.bottom <= 0) return;
  // Perspective: the picture's size goes as 1 / distance, so a few rounds settle it.
  for (int round = 0; round < 4; ++round) {
    double y0 = 1e300, y1 = -1e300;
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
      const glm::dvec3 at = camera.world_to_screen(p, width, height);
      y0 = std::min(y0, at.y);
      y1 = std::max(y1, at.y);
    }
    const RowFix fix = row_fix(y0, y1, height, rows);
    if (fix.shrink > 0.999 && std::abs(fix.shift) < 0.5) return;
    camera.distance /= fix.shrink;
    camera.pan({0, fix.shift * (fix.shrink < 1 ? fix.shrink : 1.0)}, height);
  }
}

}  // namespace voussoir::viewer
