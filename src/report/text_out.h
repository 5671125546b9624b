// Text as paprsek's outputs write it: JSON numbers with six significant digits (null where not
// finite), quoted strings, and names made safe for files.
#pragma once

#include <string>

namespace paprsek {

std::string jsonNumber(double v);
// Quotes and escapes s (quotes, backslashes and control characters).
std::string jsonString(const std::string& s);

// v with `digits` decimals ("12.35"); "-" where it is NaN (no value), "inf" where infinite.
std::string fixedNumber(double v, int digits);

// s with every character but letters, digits, "." and "-" as "_" (a file name).
std::string fileSafe(std::string s);

}  // namespace paprsek
