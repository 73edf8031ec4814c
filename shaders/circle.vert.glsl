#version 330 core
// Circle sets: power circles (radius in world units times u_pixels_per_unit)
// and markers (u_pixel_radius), one screen-aligned quad per circle expanded
// here from its four corners (a_corner = (+-1, +-1)).
layout(location = 0) in vec3 a_center;
layout(location = 1) in float a_world_radius;
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec2 a_corner;
uniform mat4 u_view_projection;
uniform vec2 u_viewport_size;
uniform float u_pixels_per_unit;
uniform float u_pixel_radius;
uniform float u_ring_width;
uniform float u_depth_bias;
out vec4 v_color;
out vec2 v_local;
flat out float v_radius;
void main() {
  vec4 c = u_view_projection * vec4(a_center, 1.0);
  float radius = a_world_radius * u_pixels_per_unit + u_pixel_radius;
  v_color = a_color;
  v_radius = radius;
  if (c.w <= 0.0 || (radius < 0.5 && u_ring_width > 0.0)) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); return; }
  float extent = radius + 0.5 * u_ring_width + 1.5;
  v_local = a_corner * extent;
  gl_Position = vec4(c.xy + a_corner * extent / (0.5 * u_viewport_size) * c.w, c.z - u_depth_bias * c.w, c.w);
}
