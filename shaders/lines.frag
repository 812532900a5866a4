#version 330 core
in vec3 vColour;

uniform bool uRoundPoints;  // drawing GL_POINTS: cut the square sprite to a disc

out vec4 fragColour;

void main() {
    if (uRoundPoints && length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
    fragColour = vec4(vColour, 1.0);
}
