// `paprsek completion bash`: the bash completion script, made from the command line's own
// definition (subcommands, their options, which options take a value) so that it never falls
// behind; the build writes it and `cmake --install` puts it where bash-completion looks.
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "apps/commands.h"
#include "core/error.h"
#include "core/image.h"
#include "lanes/simd.h"

namespace paprsek {

namespace {

// The values of the options that take one of a few words (checked where they are resolved).
std::map<std::string, std::string> choices() {
    std::string simd;  // "auto" and the targets
    for (const std::string& n : simdNames()) simd += (simd.empty() ? "" : " ") + n;
    return {{"--primary", "auto trace id-raw id-fallback id-exact"},
            {"--gl", "auto egl osmesa"},
            {"--tess", "impostor auto 0 1 2 3 4 5 uv:8x6 uv:30x22"},
            {"--proxy", "inscribed circumscribed"},
            {"--subsample", "off 20x15 80x60 32 8"},
            {"--grid-test", "ids corners"},
            {"--fill", "auto exact cpu gl"},
            {"--simd", simd},
            {"--view", "shaded id normal depth cost grid"},
            {"--progress", "auto always never"},
            {"--lights", "1,2,4,8 none"},
            {"--modes", "id-raw,id-fallback,id-exact,trace"}};
}

std::string words(const std::set<std::string>& w) {
    std::string out;
    for (const std::string& s : w) out += (out.empty() ? "" : " ") + s;
    return out;
}

// Each command's path ("render", "generate spheres") with its options and sub-commands.
void collect(const CLI::App& app, const std::string& path,
             std::map<std::string, std::set<std::string>>& options,
             std::map<std::string, std::set<std::string>>& subs, std::set<std::string>& valued) {
    std::set<std::string>& opts = options[path];
    for (const CLI::Option* o : app.get_options()) {
        if (!o->nonpositional()) continue;
        for (const std::string& n : o->get_lnames()) {
            opts.insert("--" + n);
            if (o->get_expected_max() > 0) valued.insert("--" + n);
        }
        for (const std::string& n : o->get_snames()) {
            opts.insert("-" + n);
            if (o->get_expected_max() > 0) valued.insert("-" + n);
        }
    }
    for (const CLI::App* sub : app.get_subcommands({})) {
        if (sub->get_group().empty()) continue;  // hidden, like this one
        subs[path].insert(sub->get_name());
        collect(*sub, path.empty() ? sub->get_name() : path + " " + sub->get_name(), options, subs,
                valued);
    }
}

std::string bashScript(const CLI::App& app) {
    std::map<std::string, std::set<std::string>> options, subs;
    std::set<std::string> valued;
    collect(app, "", options, subs, valued);
    std::ostringstream s;
    s << "# bash completion for paprsek: subcommands, options and their words.\n"
      << "# Written by `paprsek completion bash`; installed by `cmake --install`.\n"
      << "_paprsek() {\n"
      << "    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}\n"
      << "    local path=\"\" i w\n"
      << "    for ((i = 1; i < COMP_CWORD; i++)); do\n"
      << "        w=${COMP_WORDS[i]}\n"
      << "        case \"$path:$w\" in\n";
    for (const auto& [parent, names] : subs)
        for (const std::string& n : names)
            s << "        \"" << parent << ":" << n << "\") path=\""
              << (parent.empty() ? n : parent + " " + n) << "\" ;;\n";
    s << "        esac\n    done\n    case \"$prev\" in\n";
    std::set<std::string> chosen;
    for (const auto& [opt, values] : choices())
        if (valued.count(opt)) {
            s << "    " << opt << ") COMPREPLY=($(compgen -W \"" << values
              << "\" -- \"$cur\")); return ;;\n";
            chosen.insert(opt);
        }
    std::set<std::string> files;
    for (const std::string& v : valued)
        if (!chosen.count(v)) files.insert(v);
    s << "    ";
    bool first = true;
    for (const std::string& f : files) {
        s << (first ? "" : "|") << f;
        first = false;
    }
    s << ") COMPREPLY=($(compgen -f -- \"$cur\")); return ;;\n    esac\n    case \"$path\" in\n";
    for (const auto& [path, opts] : options) {
        std::set<std::string> w = opts;
        const auto it = subs.find(path);
        s << "    \"" << path << "\")\n";
        if (it != subs.end())
            s << "        if [[ $cur != -* ]]; then COMPREPLY=($(compgen -W \"" << words(it->second)
              << "\" -- \"$cur\")); return; fi\n";
        s << "        if [[ $cur == -* ]]; then COMPREPLY=($(compgen -W \"" << words(w)
          << "\" -- \"$cur\")); return; fi\n";
        s << "        COMPREPLY=($(compgen -f -- \"$cur\")) ;;\n";
    }
    s << "    esac\n}\ncomplete -o filenames -o bashdefault -F _paprsek paprsek\n";
    return s.str();
}

}  // namespace

Command addCompletionCommand(CLI::App& app) {
    struct Args {
        std::string shell = "bash", output;
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand("completion", "The shell completion script (bash)");
    cmd->group("");  // not listed: the build and the install use it
    cmd->add_option("shell", args->shell, "Only bash")->capture_default_str();
    cmd->add_option("-o,--output", args->output, "Write it to this file, not to stdout");
    const CLI::App* root = &app;
    return [args, root] {
        if (args->shell != "bash")
            throw Error("completion: only bash is written, not \"" + args->shell + "\"");
        const std::string script = bashScript(*root);
        if (args->output.empty())
            std::fputs(script.c_str(), stdout);
        else
            writeFileAtomic(args->output, script);
        return kExitOk;
    };
}

}  // namespace paprsek
