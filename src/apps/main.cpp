// paprsek: a real-time hybrid ray tracer. One executable, one subcommand per use.
#include <malloc.h>

#include <cstdio>
#include <exception>

#include "apps/app_util.h"
#include "apps/commands.h"
#include "apps/help_formatter.h"
#include "core/error.h"

int main(int argc, char** argv) {
    // Mesa's llvmpipe allocates its binning memory afresh every frame. With glibc's default,
    // blocks over 128 KiB are fresh mmap()ed pages each time, and the page faults cost more than
    // the drawing: the ID pass of 1,000 spheres took 46 ms instead of 10 (docs/performance.md).
    // Blocks up to 64 MiB come from the heap instead, which keeps up to 256 MiB of free memory.
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    paprsek::setCommandLine(argc, argv);
    CLI::App app{"paprsek: a real-time hybrid ray tracer", "paprsek"};
    app.require_subcommand(1);
    // Usage errors are one line too, like every other error.
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return "paprsek: " + std::string(e.what()) + " (see --help)\n";
    });
    app.set_version_flag("--version", "paprsek 0.1.0");
    // Before the subcommands, which take the formatter of the app they are added to.
    app.formatter(std::make_shared<paprsek::HelpFormatter>());
    std::vector<std::pair<CLI::App*, paprsek::Command>> commands;
    auto add = [&](paprsek::Command (*make)(CLI::App&)) {
        size_t before = app.get_subcommands({}).size();
        paprsek::Command cmd = make(app);
        commands.emplace_back(app.get_subcommands({})[before], std::move(cmd));
    };
    add(paprsek::addRenderCommand);
    add(paprsek::addInfoCommand);
    add(paprsek::addGenerateCommand);
    add(paprsek::addViewCommand);
    add(paprsek::addSweepCommand);
    add(paprsek::addBenchCommand);
    add(paprsek::addReportCommand);
    add(paprsek::addCompletionCommand);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int rc = app.exit(e);
        return rc == 0 ? 0 : paprsek::kExitUsage;
    }
    try {
        for (auto& [sub, run] : commands)
            if (sub->parsed()) return run();
    } catch (const paprsek::Error& e) {
        std::fprintf(stderr, "paprsek: %s\n", e.what());
        return paprsek::kExitError;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "paprsek: out of memory\n");
        return paprsek::kExitError;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "paprsek: internal error: %s\n", e.what());
        return paprsek::kExitError;
    }
    return paprsek::kExitUsage;
}
