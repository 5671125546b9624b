// `paprsek report DIR`: the sweep's and the bench's results as one HTML page (html_report.h).
#include <cstdio>

#include "apps/commands.h"
#include "report/html_report.h"

namespace paprsek {

Command addReportCommand(CLI::App& app) {
    struct Args {
        std::string dir, out;
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "report", "One HTML page of the sweep's and the bench's plots and tables in a folder");
    cmd->add_option("dir", args->dir,
                    "Folder of sweep.json (paprsek sweep -o DIR) and bench JSON files "
                    "(paprsek bench --json DIR/NAME.json), or sub-folders of them")
        ->required()
        ->type_name("DIR");
    cmd->add_option("-o,--output", args->out, "The page (default DIR/report.html)")
        ->type_name("FILE");
    return [args] {
        const ReportSummary s = writeReport(args->dir, args->out);
        for (const std::string& p : s.problems) std::fprintf(stderr, "report: %s\n", p.c_str());
        std::printf("report: %zu sweeps, %zu bench runs, %zu images -> %s\n", s.sweeps.size(),
                    s.benches.size(), s.images.size(),
                    (args->out.empty() ? args->dir + "/report.html" : args->out).c_str());
        return s.problems.empty() ? kExitOk : kExitError;
    };
}

}  // namespace paprsek
