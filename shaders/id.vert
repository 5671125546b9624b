// paprsek ID pass: places an instanced proxy mesh and passes its object ID on unchanged.
#version 450 core

layout(location = 0) in vec3 position;
layout(location = 1) in mat4 worldFromProxy;  // locations 1-4, one per instance
layout(location = 5) in uint objectId;        // per instance

uniform mat4 clipFromWorld;

flat out uint vObjectId;

void main() {
    vObjectId = objectId;
    gl_Position = clipFromWorld * (worldFromProxy * vec4(position, 1.0));
}
