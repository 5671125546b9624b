// The GL ID pass: draws every object's proxy (frame/proxy_plan.h) into an integer ID target
// (GL_R32UI colour, 32-bit float depth with reversed Z) and reads it back once per frame. Each
// proxy mesh is uploaded once and drawn instanced, one instance per object, so a moving object
// costs no rebuild. The readback goes into a pixel pack buffer behind a fence: submit queues the
// draw and the copy and returns, collect waits for the fence and maps the buffer, so that the
// caller's work between them runs while GL draws (frames in flight). Assumes a current GL 4.5
// context for its whole life.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "frame/id_buffer.h"

namespace paprsek {

// A GL error or sync status as its name and hexadecimal value, "GL_INVALID_OPERATION (0x0502)"
// (an unknown one by its value alone), for the ID pass's messages.
std::string glCodeText(unsigned code);

class GlIdSource : public IdSource {
  public:
    // readInSubmit: the copy of the IDs into the pack buffer is queued in submit, behind the
    // draw (on a GPU, where it runs apart from the caller); else collect makes it once the draw
    // is done (GL on the CPU, whose copy would wait for the draw in submit).
    explicit GlIdSource(const std::string& shaderDir = "", bool readInSubmit = true);
    ~GlIdSource() override;
    GlIdSource(const GlIdSource&) = delete;
    GlIdSource& operator=(const GlIdSource&) = delete;

    void submit(const Camera& camera, const ProxyPlan& plan) override;
    void collect(IdBuffer& out) override;
    bool overlaps() const override { return true; }
    std::string name() const override { return "gl"; }

  private:
    struct Instance {
        float worldFromProxy[16];
        std::uint32_t id;
    };
    struct Group {
        unsigned vao = 0, vertices = 0, indices = 0, instances = 0;
        int indexCount = 0;
        std::size_t instanceCapacity = 0;
        std::vector<Instance> batch;
    };
    using Key = std::pair<std::uint64_t, const void*>;
    Group& group(const ProxyPart& part);
    void resize(int width, int height);
    void readIntoPackBuffer(int width, int height);

    unsigned program_ = 0, impostorProgram_ = 0;
    int clipFromWorldLoc_ = -1;
    struct {
        int clipFromWorld = -1, eye = -1, forward = -1, nearPlane = -1;
    } impostorLoc_;
    unsigned fbo_ = 0, colour_ = 0, depth_ = 0, pack_ = 0;
    int width_ = 0, height_ = 0;
    std::map<Key, Group> groups_;
    void* fence_ = nullptr;  // GLsync of the pass in flight; null when none is
    int passWidth_ = 0, passHeight_ = 0;
    bool readInSubmit_ = true;
};

}  // namespace paprsek
