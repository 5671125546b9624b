// A JSON tree that remembers where each value and key stood in its file, so every scene error can
// name file:line:column. Two parsers make it: simdjson's On-Demand parser, the fast path every
// document takes first, and nlohmann-json's SAX parser, the careful path that takes over wherever
// the fast one cannot vouch for the text (any syntax error, a duplicate key, a number outside
// double or 64-bit integers, a control character in a string) and names the offending character.
// Both give the same tree and the same locations for the documents both accept.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace paprsek {

struct JsonMember;

struct JsonValue {
    enum class Kind { Null, Bool, Number, String, Array, Object };
    Kind kind = Kind::Null;
    bool boolean = false;
    double number = 0.0;
    bool integer = false;  // written without fraction or exponent
    std::string string;
    std::vector<JsonValue> items;
    std::vector<JsonMember> members;
    SourceLoc loc;

    const JsonValue* find(std::string_view key) const;
    static const char* kindName(Kind k);
};

struct JsonMember {
    std::string key;
    SourceLoc keyLoc;
    JsonValue value;
};

// The same tree: kinds, values (a number's bits, its integer flag), keys in order, and every
// location. The fast and careful paths must agree by this wherever both accept.
bool operator==(const JsonValue& a, const JsonValue& b);

// Parses text (the contents of file) or throws SceneError at the offending character: the fast
// path, then the careful one if the fast one declines.
JsonValue parseJson(const std::string& text, const std::string& file);
// The careful path alone (nlohmann-json), for tests that hold the two paths to the same answers.
JsonValue parseJsonCarefully(std::string_view text, const std::string& file);

// The elements of one array member of the root object, handed over one at a time instead of kept:
// a scene of a million objects never holds a million JSON trees. `begin` gets the element count
// before the first element; `element` gets each element (the same JsonValue, refilled: copy what
// you keep).
struct JsonArrayStream {
    std::string_view key;
    std::function<void(std::size_t count)> begin;
    std::function<void(const JsonValue& element)> element;
};

// The fast path alone. Fills root and returns true, or returns false when it cannot vouch for the
// text (the caller then parses it carefully, which names the error). With a stream whose key names
// an array member of the root object, that member's elements go to the stream and root keeps the
// member as an empty array at its place; exceptions thrown by the stream pass through. `readable`
// is how many bytes may be read from text.data(): with 64 (simdjson's padding) past the end the
// text is parsed in place, else it is copied first.
bool parseJsonFast(std::string_view text, std::size_t readable, const std::string& file,
                   JsonValue& root, const JsonArrayStream* stream = nullptr);

}  // namespace paprsek
