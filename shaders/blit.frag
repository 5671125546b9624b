// paprsek presenter: the CPU-traced pixels, one texel per pixel (the image's row 0 is its top).
#version 450 core

layout(binding = 0) uniform sampler2D image;
uniform int imageHeight;

out vec4 colour;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    colour = vec4(texelFetch(image, ivec2(p.x, imageHeight - 1 - p.y), 0).rgb, 1.0);
}
