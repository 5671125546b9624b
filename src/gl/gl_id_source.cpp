#include "gl/gl_id_source.h"

#include <glad/gl.h>

#include <chrono>
#include <cstdio>

#include "core/clock.h"
#include "core/error.h"
#include "gl/shader.h"

namespace paprsek {

std::string glCodeText(unsigned code) {
    const char* name = nullptr;
    switch (code) {
        case GL_INVALID_ENUM:
            name = "GL_INVALID_ENUM";
            break;
        case GL_INVALID_VALUE:
            name = "GL_INVALID_VALUE";
            break;
        case GL_INVALID_OPERATION:
            name = "GL_INVALID_OPERATION";
            break;
        case GL_STACK_OVERFLOW:
            name = "GL_STACK_OVERFLOW";
            break;
        case GL_STACK_UNDERFLOW:
            name = "GL_STACK_UNDERFLOW";
            break;
        case GL_OUT_OF_MEMORY:
            name = "GL_OUT_OF_MEMORY";
            break;
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            name = "GL_INVALID_FRAMEBUFFER_OPERATION";
            break;
        case GL_TIMEOUT_EXPIRED:
            name = "GL_TIMEOUT_EXPIRED";
            break;
        case GL_WAIT_FAILED:
            name = "GL_WAIT_FAILED";
            break;
        default:
            break;
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", code);
    return name ? std::string(name) + " (" + hex + ")" : std::string(hex);
}

namespace {

using Clock = std::chrono::steady_clock;

// Reversed-Z perspective with the far plane at infinity: depth = near / distance, 1 at the near
// plane, falling towards 0; with a float depth buffer this keeps a relative precision of about
// 2^-23 at every distance. Of camera-relative points (world axes, origin at the eye): the ID
// pass places every proxy relative to the eye on the CPU (the tracer's camera space, 3.1.2.1), so
// that no GPU arithmetic subtracts two large coordinates (a scene 100 units from the origin
// lost 1% of a 0.0007-unit sphere's radius to it).
Mat4 clipFromEye(const Camera& cam, float nearPlane) {
    Mat4 view(1.0f);
    for (int c = 0; c < 3; ++c) {
        view[c][0] = cam.right[c];
        view[c][1] = cam.up[c];
        view[c][2] = -cam.forward[c];
    }
    Mat4 proj(0.0f);
    float f = 1.0f / cam.tanHalfFovY;
    proj[0][0] = f * float(cam.height) / float(cam.width);
    proj[1][1] = f;
    proj[2][3] = -1.0f;
    proj[3][2] = nearPlane;
    return proj * view;
}

}  // namespace

GlIdSource::GlIdSource(const std::string& shaderDir, bool readInSubmit)
    : readInSubmit_(readInSubmit) {
    program_ = compileProgram("id.vert", "id.frag", shaderDir);
    clipFromWorldLoc_ = glGetUniformLocation(program_, "clipFromWorld");
    impostorProgram_ = compileProgram("impostor.vert", "impostor.frag", shaderDir);
    impostorLoc_.clipFromWorld = glGetUniformLocation(impostorProgram_, "clipFromWorld");
    impostorLoc_.eye = glGetUniformLocation(impostorProgram_, "eye");
    impostorLoc_.forward = glGetUniformLocation(impostorProgram_, "forward");
    impostorLoc_.nearPlane = glGetUniformLocation(impostorProgram_, "nearPlane");
    glGenFramebuffers(1, &fbo_);
}

GlIdSource::~GlIdSource() {
    for (auto& [key, g] : groups_) {
        glDeleteVertexArrays(1, &g.vao);
        GLuint buffers[3] = {g.vertices, g.indices, g.instances};
        glDeleteBuffers(3, buffers);
    }
    if (fence_) glDeleteSync(static_cast<GLsync>(fence_));
    if (colour_) glDeleteTextures(1, &colour_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    if (pack_) glDeleteBuffers(1, &pack_);
    glDeleteFramebuffers(1, &fbo_);
    glDeleteProgram(program_);
    glDeleteProgram(impostorProgram_);
}

void GlIdSource::resize(int width, int height) {
    if (width == width_ && height == height_) return;
    if (colour_) glDeleteTextures(1, &colour_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    glGenTextures(1, &colour_);
    glBindTexture(GL_TEXTURE_2D, colour_);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_R32UI, width, height);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw Error("GL: the ID framebuffer (R32UI + DEPTH32F) is incomplete");
    if (!pack_) glGenBuffers(1, &pack_);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pack_);
    glBufferData(GL_PIXEL_PACK_BUFFER,
                 GLsizeiptr(size_t(width) * size_t(height) * sizeof(std::uint32_t)), nullptr,
                 GL_STREAM_READ);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    width_ = width;
    height_ = height;
}

GlIdSource::Group& GlIdSource::group(const ProxyPart& part) {
    std::uint64_t code = std::uint64_t(part.kind) << 56;
    if (part.kind == ProxyPart::Kind::Sphere)
        code |= std::uint64_t(part.tess.kind) << 48 |
                (part.tess.kind == SphereTessellation::Kind::Icosphere
                     ? std::uint64_t(part.tess.level)
                     : std::uint64_t(part.tess.slices) << 16 | std::uint64_t(part.tess.stacks));
    Key key{code,
            part.kind == ProxyPart::Kind::Mesh ? static_cast<const void*>(part.mesh) : nullptr};
    auto it = groups_.find(key);
    if (it != groups_.end()) return it->second;

    ProxyMesh mesh;
    switch (part.kind) {
        case ProxyPart::Kind::Sphere:
            mesh = sphereProxy(part.tess);
            break;
        case ProxyPart::Kind::Cube:
            mesh = unitCube();
            break;
        case ProxyPart::Kind::Plane:
            mesh = planeFan();
            break;
        case ProxyPart::Kind::Mesh:
            mesh.positions = part.mesh->positions;
            mesh.indices = part.mesh->indices;
            break;
        case ProxyPart::Kind::Impostor:
            mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
            mesh.indices = {0, 1, 2, 0, 2, 3};
            break;
    }
    Group g;
    g.indexCount = int(mesh.indices.size());
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    GLuint buffers[3];
    glGenBuffers(3, buffers);
    g.vertices = buffers[0];
    g.indices = buffers[1];
    g.instances = buffers[2];
    glBindBuffer(GL_ARRAY_BUFFER, g.vertices);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.positions.size() * sizeof(Vec3)),
                 mesh.positions.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3), nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, g.instances);
    for (int c = 0; c < 4; ++c) {
        glEnableVertexAttribArray(GLuint(1 + c));
        glVertexAttribPointer(GLuint(1 + c), 4, GL_FLOAT, GL_FALSE, sizeof(Instance),
                              reinterpret_cast<const void*>(sizeof(float) * 4 * size_t(c)));
        glVertexAttribDivisor(GLuint(1 + c), 1);
    }
    // IDs are integers all the way: glVertexAttribIPointer, a flat varying, an R32UI target.
    glEnableVertexAttribArray(5);
    glVertexAttribIPointer(5, 1, GL_UNSIGNED_INT, sizeof(Instance),
                           reinterpret_cast<const void*>(offsetof(Instance, id)));
    glVertexAttribDivisor(5, 1);
    glBindVertexArray(0);
    return groups_.emplace(key, std::move(g)).first->second;
}

void GlIdSource::readIntoPackBuffer(int width, int height) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pack_);
    glReadPixels(0, 0, width, height, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

void GlIdSource::submit(const Camera& camera, const ProxyPlan& plan) {
    if (fence_) throw Error("GL: an ID pass was submitted while one was in flight");
    auto start = Clock::now();
    resize(camera.width, camera.height);
    for (auto& [key, g] : groups_) g.batch.clear();
    for (const ProxyPart& part : plan.parts) {
        Instance inst;
        const float* m = &part.worldFromProxy[0][0];
        std::copy(m, m + 16, inst.worldFromProxy);
        for (int a = 0; a < 3; ++a) inst.worldFromProxy[12 + a] -= camera.position[a];
        inst.id = part.id;
        group(part).batch.push_back(inst);
    }

    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, camera.width, camera.height);
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    const GLuint clearId[4] = {kNoObject, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 0, clearId);
    const GLfloat clearDepth = 0.0f;
    glClearBufferfv(GL_DEPTH, 0, &clearDepth);
    const Mat4 clip = clipFromEye(camera, plan.nearPlane);
    const Vec3 eye(0.0f);  // camera-relative
    glUseProgram(impostorProgram_);
    glUniformMatrix4fv(impostorLoc_.clipFromWorld, 1, GL_FALSE, &clip[0][0]);
    glUniform3fv(impostorLoc_.eye, 1, &eye[0]);
    glUniform3fv(impostorLoc_.forward, 1, &camera.forward[0]);
    glUniform1f(impostorLoc_.nearPlane, plan.nearPlane);
    glUseProgram(program_);
    glUniformMatrix4fv(clipFromWorldLoc_, 1, GL_FALSE, &clip[0][0]);
    const std::uint64_t impostorCode = std::uint64_t(ProxyPart::Kind::Impostor) << 56;
    for (auto& [key, g] : groups_) {
        if (g.batch.empty()) continue;
        glUseProgram(key.first == impostorCode ? impostorProgram_ : program_);
        glBindBuffer(GL_ARRAY_BUFFER, g.instances);
        if (g.batch.size() > g.instanceCapacity) {
            g.instanceCapacity = g.batch.size();
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(g.instanceCapacity * sizeof(Instance)),
                         nullptr, GL_STREAM_DRAW);
        }
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(g.batch.size() * sizeof(Instance)),
                        g.batch.data());
        glBindVertexArray(g.vao);
        glDrawElementsInstanced(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr,
                                GLsizei(g.batch.size()));
    }
    glBindVertexArray(0);
    // On a GPU the copy into the pack buffer is queued behind the draw, and the fence follows
    // both; where GL runs on the CPU the copy is done at once by the calling thread, waiting for
    // the draw, so there it is left to collect.
    if (readInSubmit_) readIntoPackBuffer(camera.width, camera.height);
    if (GLenum e = glGetError(); e != GL_NO_ERROR)
        throw Error("GL: the ID pass failed (" + glCodeText(e) + ")");
    fence_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glFlush();
    passWidth_ = camera.width;
    passHeight_ = camera.height;
    stats_ = IdPassStats{};
    stats_.submitMs = msSince(start);
    stats_.triangles = plan.triangles;
}

void GlIdSource::collect(IdBuffer& out) {
    if (!fence_) throw Error("GL: no ID pass to collect");
    auto waitStart = Clock::now();
    GLsync fence = static_cast<GLsync>(fence_);
    fence_ = nullptr;
    GLenum waited = GL_TIMEOUT_EXPIRED;
    // Flushed in submit already; a second of waits at a time, so that a lost context cannot hang.
    for (int i = 0; i < 60 && waited == GL_TIMEOUT_EXPIRED; ++i)
        waited = glClientWaitSync(fence, 0, GLuint64(1000000000));
    glDeleteSync(fence);
    if (waited != GL_ALREADY_SIGNALED && waited != GL_CONDITION_SATISFIED)
        throw Error("GL: the ID pass did not finish (fence wait " + glCodeText(waited) + ")");
    stats_.renderMs = stats_.submitMs + msSince(waitStart);

    auto readStart = Clock::now();
    const int w = passWidth_, h = passHeight_;
    if (!readInSubmit_) readIntoPackBuffer(w, h);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pack_);
    const auto* ids = static_cast<const std::uint32_t*>(glMapBufferRange(
        GL_PIXEL_PACK_BUFFER, 0, GLsizeiptr(size_t(w) * size_t(h) * sizeof(std::uint32_t)),
        GL_MAP_READ_BIT));
    if (!ids) {
        glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        throw Error("GL: the ID buffer could not be mapped (" + glCodeText(glGetError()) + ")");
    }
    // GL's row 0 is the bottom row; the ID buffer's is the top. Flipped here, once.
    out.width = w;
    out.height = h;
    out.ids.resize(size_t(w) * size_t(h));
    const size_t sw = size_t(w);
    for (int y = 0; y < h; ++y)
        std::copy_n(&ids[size_t(h - 1 - y) * sw], sw, &out.ids[size_t(y) * sw]);
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    stats_.readbackMs = msSince(readStart);
}

}  // namespace paprsek
