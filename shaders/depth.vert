#version 330 core
// The depth-only pass of a translucent surface (its nearest layer, before it is blended): the same
// position as surface.vert, to the bit (invariant in both), and nothing else.
layout(location = 0) in vec3 aPosition;

uniform mat4 uView;
uniform mat4 uProjection;

invariant gl_Position;

void main() {
    vec4 eye = uView * vec4(aPosition, 1.0);
    gl_Position = uProjection * eye;
}
