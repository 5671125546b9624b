// paprsek viewer: on-screen text and rectangles, blended over the frame.
#version 450 core

in vec4 vColour;
out vec4 colour;

void main() { colour = vColour; }
