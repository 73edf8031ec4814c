#version 330 core
// Two-sided headlight shading with a soft key light; unshaded for overlays.
in vec3 v_normal;
in vec4 v_color;
uniform int u_shaded;
out vec4 o_color;
void main() {
  if (u_shaded == 0) { o_color = v_color; return; }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 key = normalize(vec3(0.35, 0.55, 0.75));
  float head = abs(n.z);
  float diffuse = 0.55 * head + 0.30 * max(dot(n, key), 0.0);
  float specular = 0.12 * pow(head, 24.0);
  o_color = vec4(v_color.rgb * (0.28 + diffuse) + vec3(specular), v_color.a);
}
