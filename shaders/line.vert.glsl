#version 330 core
// Curve networks as thick screen-space quads, expanded here (no geometry
// shader: llvmpipe runs those slowly). Every edge has four vertices: each
// endpoint twice (a_side = -1, +1); a_other is the edge's other endpoint and
// a_end says which end this is. A one-pixel feather anti-aliases the sides;
// u_depth_bias pulls edges towards the camera so they stay visible on a surface.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_other;
layout(location = 2) in vec4 a_color;
layout(location = 3) in float a_width;
layout(location = 4) in vec2 a_side_end;
uniform mat4 u_view_projection;
uniform vec2 u_viewport_size;
uniform float u_depth_bias;
uniform float u_width_scale;
out vec4 v_color;
out float v_across;
out float v_half_width;
void main() {
  vec4 p = u_view_projection * vec4(a_position, 1.0);
  vec4 q = u_view_projection * vec4(a_other, 1.0);
  v_color = a_color;
  float width = a_width * u_width_scale;
  v_half_width = 0.5 * width;
  float half_width = 0.5 * width + 1.0;
  v_across = a_side_end.x * half_width;
  if (p.w <= 0.0 || q.w <= 0.0) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); return; }
  vec2 sp = p.xy / p.w * 0.5 * u_viewport_size, sq = q.xy / q.w * 0.5 * u_viewport_size;
  vec2 d = a_side_end.y < 0.5 ? sq - sp : sp - sq;  // always from the first end to the second
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 offset = vec2(-dir.y, dir.x) * a_side_end.x * half_width / (0.5 * u_viewport_size);
  gl_Position = vec4(p.xy + offset * p.w, p.z - u_depth_bias * p.w, p.w);
}
