#include "apps/help_formatter.h"

#include <sstream>

namespace paprsek {

namespace {

// CLI11's type name, up to the validators it appends after a colon, in a user's word.
std::string plainType(const std::string& typeName) {
    const std::string base = typeName.substr(0, typeName.find(':'));
    if (base == "INT" || base == "UINT") return "N";
    if (base == "FLOAT") return "X";
    return base;
}

// The validators' part of CLI11's type name in words: "INT in [0 - 64]" as "0 to 64",
// "NONNEGATIVE" as "at least 0", "POSITIVE" as "above 0"; empty where there is none.
std::string rangeWords(const std::string& typeName) {
    const std::size_t colon = typeName.find(':');
    if (colon == std::string::npos) return "";
    const std::string v = typeName.substr(colon + 1);
    if (v == "NONNEGATIVE") return "at least 0";
    if (v == "POSITIVE") return "above 0";
    const std::size_t open = v.find('['), dash = v.find(" - "), close = v.find(']');
    if (open == std::string::npos || dash == std::string::npos || close == std::string::npos ||
        !(open < dash && dash < close))
        return "";
    return v.substr(open + 1, dash - open - 1) + " to " + v.substr(dash + 3, close - dash - 3);
}

}  // namespace

std::string HelpFormatter::make_option_desc(const CLI::Option* opt) const {
    std::string desc = CLI::Formatter::make_option_desc(opt);
    const std::string range = rangeWords(opt->get_type_name());
    if (!range.empty()) desc += " (" + range + ")";
    return desc;
}

std::string HelpFormatter::make_option_opts(const CLI::Option* opt) const {
    if (!opt->get_option_text().empty()) return " " + opt->get_option_text();
    std::ostringstream out;
    if (opt->get_type_size() != 0) {
        if (!opt->get_type_name().empty()) out << " " << plainType(opt->get_type_name());
        if (!opt->get_default_str().empty()) out << "=" << opt->get_default_str();
        if (opt->get_expected_max() == CLI::detail::expected_max_vector_size)
            out << " ...";
        else if (opt->get_expected_min() > 1)
            out << " x " << opt->get_expected();
        if (opt->get_required()) out << " (required)";
    }
    return out.str();
}

}  // namespace paprsek
