// `paprsek info`: the machine and every GL backend, whether it works here and what it reports.
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <thread>

#include "apps/app_util.h"
#include "apps/commands.h"
#include "core/error.h"
#include "lanes/simd.h"
#include "platform/gl_context.h"
#include "scene/model_import.h"

namespace paprsek {

namespace {

void probe(const char* name, const std::function<std::unique_ptr<GlContext>()>& create) {
    try {
        std::unique_ptr<GlContext> ctx = create();
        GlInfo info = currentGlInfo();
        std::printf("  %-8s works: %s | %s | %s (%s)\n", name, info.vendor.c_str(),
                    info.renderer.c_str(), info.version.c_str(), ctx->name().c_str());
    } catch (const Error& e) {
        std::printf("  %-8s unavailable: %s\n", name, e.what());
    }
}

bool g_formatsOnly = false;

int run() {
    const std::vector<std::string>& formats = allModelExtensions();
    if (g_formatsOnly) {  // for scripts: one extension a line
        for (const std::string& e : formats) std::printf("%s\n", e.c_str());
        return kExitOk;
    }
    std::printf("paprsek 0.1.0\n");
    std::printf("cpu threads: %u\n", std::thread::hardware_concurrency());
    std::printf("assets: %s\n", assetDir().c_str());
    std::printf("SIMD targets (--simd), the widest first; in use: %s\n", simdInUse().c_str());
    for (const SimdTarget& t : simdTargets())
        std::printf("  %-8s %2d float lane%s, %s\n", t.name.c_str(), t.floatLanes,
                    t.floatLanes == 1 ? "" : "s",
                    t.supported ? "supported" : "not supported by this CPU");
    std::printf("GL backends:\n");
    probe("egl", createEglContext);
    probe("osmesa", createOsMesaContext);
    probe("glfw", [] { return createGlfwContext(64, 64, false); });
    std::printf("model formats (read through assimp), %zu extensions:\n ", formats.size());
    int column = 1;
    for (const std::string& e : formats) {
        if (column + int(e.size()) + 2 > 100) {
            std::printf("\n ");
            column = 1;
        }
        column += std::printf(" .%s", e.c_str());
    }
    std::printf("\n");
    return kExitOk;
}

}  // namespace

Command addInfoCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("info",
                                       "List the GL backends and whether they work here, the SIMD "
                                       "targets and the model formats");
    cmd->add_flag("--model-formats", g_formatsOnly,
                  "Print only the model files' extensions paprsek reads, one a line");
    return run;
}

}  // namespace paprsek
