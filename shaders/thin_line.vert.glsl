#version 330 core
// Curve networks in dense views (edges a few pixels long on screen): plain
// one-pixel GL_LINES, two vertices per edge with the edge's colour. Four
// times fewer vertices than the quads of line.vert.glsl, and no quad setup:
// on a software rasteriser (llvmpipe) vertex work dominates such views.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
uniform mat4 u_view_projection;
uniform float u_depth_bias;
out vec4 v_color;
void main() {
  vec4 p = u_view_projection * vec4(a_position, 1.0);
  gl_Position = vec4(p.xy, p.z - u_depth_bias * p.w, p.w);
  v_color = a_color;
}
