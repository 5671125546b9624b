// paprsek presenter: the adaptive grid's interpolated squares, two triangles each, with the
// corner terms of frame/adaptive_grid.h (window pixels, y down).
#version 450 core

layout(location = 0) in vec2 position;
layout(location = 1) in vec3 lightMod;  // multiplies the surface texture
layout(location = 2) in vec3 lightAdd;  // added: specular, refraction, deeper reflections
layout(location = 3) in vec3 reflMod;   // multiplies the reflected surface's texture
layout(location = 4) in vec3 uvq;      // (u, v, 1) / view depth: perspective-correct uv
layout(location = 5) in vec3 reflUvq;  // the same for the reflected surface's mirror image

uniform vec2 viewport;

noperspective out vec3 vLightMod;
noperspective out vec3 vLightAdd;
noperspective out vec3 vReflMod;
noperspective out vec3 vUvq;
noperspective out vec3 vReflUvq;

void main() {
    vLightMod = lightMod;
    vLightAdd = lightAdd;
    vReflMod = reflMod;
    vUvq = uvq;
    vReflUvq = reflUvq;
    gl_Position = vec4(2.0 * position.x / viewport.x - 1.0, 1.0 - 2.0 * position.y / viewport.y,
                       0.0, 1.0);
}
