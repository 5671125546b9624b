// The help text's option column in users' words: "--depth N", "--min-weight X=1/1024", not the
// library's type and validator labels ("INT:INT in [0 - 64]", "FLOAT:NONNEGATIVE=0.000976562").
// A validator's range goes to the end of the description instead ("(0 to 64)", "(above 0)").
#pragma once

#include <CLI/CLI.hpp>

namespace paprsek {

class HelpFormatter : public CLI::Formatter {
  public:
    std::string make_option_opts(const CLI::Option* opt) const override;
    std::string make_option_desc(const CLI::Option* opt) const override;
};

}  // namespace paprsek
