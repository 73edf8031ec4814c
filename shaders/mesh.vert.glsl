#version 330 core
// Surface meshes: per-vertex position, normal and colour.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
uniform mat4 u_view_projection;
uniform mat4 u_view;
out vec3 v_normal;
out vec4 v_color;
void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  v_normal = mat3(u_view) * a_normal;
  v_color = a_color;
}
