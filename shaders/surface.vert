#version 330 core
// Lit surfaces (skull, face, dowels): positions and normals to eye space, colours to linear light.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColour;

uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;  // inverse transpose of uView's upper 3 x 3

out vec3 vEyePosition;
out vec3 vEyeNormal;
out vec3 vColour;  // linear (gamma 2 approximates sRGB; cheap on a CPU rasteriser)

invariant gl_Position;  // equal to depth.vert's (the translucent surfaces' depth pass)

void main() {
    vec4 eye = uView * vec4(aPosition, 1.0);
    vEyePosition = eye.xyz;
    vEyeNormal = uNormalMatrix * aNormal;
    vColour = aColour * aColour;
    gl_Position = uProjection * eye;
}
