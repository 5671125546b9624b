// CLI11's range check in paprsek's words. CLI::Range writes its bounds with std::to_string, so a
// float bound reads "0.000000 to 179.899994"; this one writes each number as the shortest decimal
// that reads back to it ("0 to 179.9"), and keeps Range's description ("FLOAT in [0 - 179.9]"),
// which the help formatter turns into words.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace paprsek {

template <class T>
std::string shortestNumber(T value) {
    char buf[64];
    if (double(value) > -1e15 && double(value) < 1e15)  // fixed point: "3600", "0.25"
        for (int decimals = 0; decimals <= 9; ++decimals) {
            std::snprintf(buf, sizeof buf, "%.*f", decimals, double(value));
            if (T(std::strtod(buf, nullptr)) == value) return buf;
        }
    std::snprintf(buf, sizeof buf, "%.17g", double(value));
    return buf;
}

template <class T>
CLI::Validator cliRange(T lo, T hi) {
    std::ostringstream desc;
    desc << CLI::detail::type_name<T>() << " in [" << lo << " - " << hi << "]";
    return CLI::Validator(
        [lo, hi](std::string& input) {
            T value;
            const bool number = CLI::detail::lexical_cast(input, value);
            if (number && !(value < lo || value > hi)) return std::string();
            const std::string range = shortestNumber(lo) + " to " + shortestNumber(hi);
            // "--depth -o out.png": the option took the next one as its value.
            if (!number && input.size() > 1 && input[0] == '-')
                return "needs a number from " + range + ", not the option " + input;
            if (!number) return "needs a number from " + range + ", not \"" + input + "\"";
            return "needs a number from " + range + ", not " + input;
        },
        desc.str());
}

}  // namespace paprsek
