#version 330 core
in vec4 v_color;
in vec2 v_local;
flat in float v_radius;
uniform float u_ring_width;
out vec4 o_color;
void main() {
  float d = length(v_local);
  float alpha;
  vec3 rgb = v_color.rgb;
  if (u_ring_width > 0.0) {
    alpha = clamp(0.5 * u_ring_width + 0.5 - abs(d - v_radius), 0.0, 1.0);
  } else {
    alpha = clamp(v_radius + 0.5 - d, 0.0, 1.0);
    // A dark rim so markers read on any background.
    rgb = mix(rgb, rgb * 0.45, clamp(d - (v_radius - 1.3), 0.0, 1.0));
  }
  if (alpha <= 0.0) discard;
  o_color = vec4(rgb, v_color.a * alpha);
}
