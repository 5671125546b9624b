#include "gl/gl_objects.h"

#include <glad/gl.h>

namespace paprsek {

GlObjectCount liveGlObjects(unsigned maxName) {
    GlObjectCount c;
    for (GLuint n = 1; n <= maxName; ++n) {
        c.textures += glIsTexture(n) == GL_TRUE;
        c.buffers += glIsBuffer(n) == GL_TRUE;
        c.vertexArrays += glIsVertexArray(n) == GL_TRUE;
        c.framebuffers += glIsFramebuffer(n) == GL_TRUE;
        c.renderbuffers += glIsRenderbuffer(n) == GL_TRUE;
        c.programs += glIsProgram(n) == GL_TRUE;
        c.shaders += glIsShader(n) == GL_TRUE;
    }
    return c;
}

}  // namespace paprsek
