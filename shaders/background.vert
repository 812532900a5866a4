#version 330 core
// A vertical gradient behind everything: one triangle covering the viewport, from gl_VertexID.
out float vHeight;  // 0 at the bottom of the viewport, 1 at the top

void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));  // (0,0) (2,0) (0,2)
    vHeight = corner.y;
    gl_Position = vec4(2.0 * corner - 1.0, 1.0, 1.0);
}
