// Counts the GL objects alive in the current context, by name (glIs*), for the viewer's leak
// check: a count that grows over a long session is a leak of GL objects.
#pragma once

namespace paprsek {

struct GlObjectCount {
    int textures = 0, buffers = 0, vertexArrays = 0, framebuffers = 0, renderbuffers = 0,
        programs = 0, shaders = 0;
    int total() const {
        return textures + buffers + vertexArrays + framebuffers + renderbuffers + programs +
               shaders;
    }
};

// Probes names 1..maxName of every kind. Objects that were generated but never bound do not
// exist yet in GL's sense and are not counted.
GlObjectCount liveGlObjects(unsigned maxName = 1u << 16);

}  // namespace paprsek
