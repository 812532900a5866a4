#version 330 core
uniform vec3 uColour;  // sRGB
uniform float uOpacity;

out vec4 fragColour;

void main() {
    fragColour = vec4(uColour, uOpacity);
}
