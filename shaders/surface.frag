#version 330 core
// Two-sided lighting in eye space: a warm key light above and to the left of the viewer, a cool fill from
// the right, a rim light from behind, and a sky/ground ambient. Computed in linear light with gamma 2 as
// the transfer curve (close to sRGB, and square roots are cheap on Mesa's llvmpipe).
in vec3 vEyePosition;
in vec3 vEyeNormal;
in vec3 vColour;

uniform vec3 uAlbedo;          // linear
uniform bool uVertexColours;   // use the mesh's colours instead of uAlbedo
uniform float uOpacity;
uniform float uEdgeOpacity;    // translucent surfaces grow opaque towards their silhouettes by this much (0..1)
uniform float uSpecular;       // strength of the key light's highlight (0: matte)
uniform float uShininess;      // Blinn-Phong exponent
uniform float uWrap;           // diffuse wrap round the terminator (0: Lambert; skin ~0.3)
uniform bool uOrthographic;

out vec4 fragColour;

float diffuse(vec3 n, vec3 l) { return max((dot(n, l) + uWrap) / (1.0 + uWrap), 0.0); }

void main() {
    vec3 v = uOrthographic ? vec3(0.0, 0.0, 1.0) : normalize(-vEyePosition);
    vec3 n = normalize(vEyeNormal);
    float facing = dot(n, v);
    if (facing < 0.0) {  // two-sided: whichever side faces the viewer is lit
        n = -n;
        facing = -facing;
    }

    const vec3 keyDir = vec3(-0.4498, 0.5498, 0.6997);  // normalize(-0.45, 0.55, 0.70)
    const vec3 fillDir = vec3(0.6543, 0.0503, 0.7549);  // normalize(0.65, 0.05, 0.75)
    const vec3 rimDir = vec3(0.1008, 0.3528, -0.9303);  // normalize(0.10, 0.35, -0.93)
    const vec3 keyColour = vec3(0.80, 0.77, 0.72);
    const vec3 fillColour = vec3(0.17, 0.19, 0.22);
    const vec3 rimColour = vec3(0.25);
    const vec3 sky = vec3(0.17, 0.18, 0.20);
    const vec3 ground = vec3(0.06, 0.055, 0.05);

    vec3 albedo = uVertexColours ? vColour : uAlbedo;
    vec3 light = mix(ground, sky, 0.5 + 0.5 * n.y) + keyColour * diffuse(n, keyDir) +
                 fillColour * diffuse(n, fillDir) + rimColour * diffuse(n, rimDir);
    float highlight = dot(n, keyDir) > 0.0 ? pow(max(dot(n, normalize(keyDir + v)), 0.0), uShininess) : 0.0;
    vec3 colour = albedo * light + uSpecular * highlight * keyColour;
    // Fresnel-like edges keep a translucent surface's shape readable over what lies behind it.
    float rim = 1.0 - facing;
    float alpha = mix(uOpacity, 1.0, uEdgeOpacity * rim * rim * rim);
    fragColour = vec4(sqrt(clamp(colour, 0.0, 1.0)), alpha);
}
