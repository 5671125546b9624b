// paprsek presenter: Gouraud-interpolated lighting modulating the surface's bitmap (unit 0) and,
// in the same pass, the reflected surface's bitmap (unit 1): the thesis's multitexturing.
#version 450 core

layout(binding = 0) uniform sampler2D surfaceTexture;
layout(binding = 1) uniform sampler2D reflectedTexture;
uniform float uvScale;      // 1 for bitmaps; a checker is a 2x2 texture read at uv * scale / 2
uniform float reflUvScale;

noperspective in vec3 vLightMod;
noperspective in vec3 vLightAdd;
noperspective in vec3 vReflMod;
noperspective in vec3 vUvq;
noperspective in vec3 vReflUvq;

out vec4 colour;

void main() {
    // Where q is 0 (no texture) the unit reads the white texture anywhere.
    vec2 uv = vUvq.z > 0.0 ? vUvq.xy / vUvq.z : vec2(0.0);
    vec2 reflUv = vReflUvq.z > 0.0 ? vReflUvq.xy / vReflUvq.z : vec2(0.0);
    vec3 surface = texture(surfaceTexture, uv * uvScale).rgb;
    vec3 reflected = texture(reflectedTexture, reflUv * reflUvScale).rgb;
    colour = vec4(surface * vLightMod + reflected * vReflMod + vLightAdd, 1.0);
}
