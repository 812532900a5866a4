#version 330 core
// Two-sided lighting in eye space: a warm key light above and to the left of the viewer, a cool fill from
// the right, a rim light from behind, and a sky/ground ambient. Computed in linear light; written as sRGB.
in vec3 vEyePosition;
in vec3 vEyeNormal;
in vec3 vColour;

uniform vec3 uAlbedo;          // sRGB
uniform bool uVertexColours;   // use the mesh's colours instead of uAlbedo
uniform float uOpacity;
uniform float uSpecular;       // strength of the highlights (0: matte)
uniform float uShininess;      // Blinn-Phong exponent
uniform float uWrap;           // diffuse wrap round the terminator (0: Lambert; skin ~0.3)
uniform bool uOrthographic;

out vec4 fragColour;

vec3 toLinear(vec3 c) { return pow(c, vec3(2.2)); }

float diffuse(vec3 n, vec3 l) { return max((dot(n, l) + uWrap) / (1.0 + uWrap), 0.0); }

float highlight(vec3 n, vec3 l, vec3 v) {
    vec3 h = normalize(l + v);
    return pow(max(dot(n, h), 0.0), uShininess) * step(0.0, dot(n, l));
}

void main() {
    vec3 v = uOrthographic ? vec3(0.0, 0.0, 1.0) : normalize(-vEyePosition);
    vec3 n = normalize(vEyeNormal);
    if (dot(n, v) < 0.0) n = -n;  // two-sided: whichever side faces the viewer is lit

    const vec3 keyDir = normalize(vec3(-0.45, 0.55, 0.70));
    const vec3 fillDir = normalize(vec3(0.65, 0.05, 0.75));
    const vec3 rimDir = normalize(vec3(0.10, 0.35, -0.93));
    const vec3 keyColour = vec3(1.00, 0.96, 0.90) * 0.80;
    const vec3 fillColour = vec3(0.78, 0.85, 1.00) * 0.22;
    const vec3 rimColour = vec3(1.00, 1.00, 1.00) * 0.25;
    const vec3 sky = vec3(0.17, 0.18, 0.20);
    const vec3 ground = vec3(0.06, 0.055, 0.05);

    vec3 albedo = toLinear(uVertexColours ? vColour : uAlbedo);
    vec3 ambient = mix(ground, sky, 0.5 + 0.5 * n.y);
    vec3 light = ambient + keyColour * diffuse(n, keyDir) + fillColour * diffuse(n, fillDir)
               + rimColour * diffuse(n, rimDir);
    vec3 colour = albedo * light;
    colour += uSpecular * (keyColour * highlight(n, keyDir, v) + fillColour * highlight(n, fillDir, v));
    fragColour = vec4(pow(clamp(colour, 0.0, 1.0), vec3(1.0 / 2.2)), uOpacity);
}
