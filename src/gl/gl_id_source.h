// The GL ID pass: draws every object's proxy (frame/proxy_plan.h) into an integer ID target
// (GL_R32UI colour, 32-bit float depth with reversed Z) and reads it back once per frame. Each
// proxy mesh is uploaded once and drawn instanced, one instance per object, so a moving object
// costs no rebuild. Assumes a current GL 4.5 context for its whole life.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "frame/id_buffer.h"

namespace paprsek {

class GlIdSource : public IdSource {
  public:
    explicit GlIdSource(const std::string& shaderDir = "");
    ~GlIdSource() override;
    GlIdSource(const GlIdSource&) = delete;
    GlIdSource& operator=(const GlIdSource&) = delete;

    void render(const Camera& camera, const ProxyPlan& plan, IdBuffer& out) override;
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

    unsigned program_ = 0, impostorProgram_ = 0;
    int clipFromWorldLoc_ = -1;
    struct {
        int clipFromWorld = -1, eye = -1, forward = -1, nearPlane = -1;
    } impostorLoc_;
    unsigned fbo_ = 0, colour_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
    std::map<Key, Group> groups_;
    std::vector<std::uint32_t> readback_;
};

}  // namespace paprsek
