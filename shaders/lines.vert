#version 330 core
// Coloured segments and round points: control nets, dowel-to-face lines.
layout(location = 0) in vec3 aPosition;
layout(location = 2) in vec3 aColour;

uniform mat4 uViewProjection;
uniform float uPointSize;  // pixels, for GL_POINTS

out vec3 vColour;

void main() {
    vColour = aColour;
    gl_PointSize = uPointSize;
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
