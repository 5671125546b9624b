// paprsek viewer: on-screen text and rectangles, in window pixels (y down).
#version 450 core

layout(location = 0) in vec2 position;
layout(location = 1) in vec4 colour;

uniform vec2 viewport;

out vec4 vColour;

void main() {
    vColour = colour;
    gl_Position = vec4(2.0 * position.x / viewport.x - 1.0, 1.0 - 2.0 * position.y / viewport.y,
                       0.0, 1.0);
}
