// A JSON tree that remembers where each value and key stood in its file, so every scene error can
// name file:line:column. Parsing is nlohmann-json's SAX parser; paprsek adds the locations.
#pragma once

#include <string>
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

    const JsonValue* find(const std::string& key) const;
    static const char* kindName(Kind k);
};

struct JsonMember {
    std::string key;
    SourceLoc keyLoc;
    JsonValue value;
};

// Parses text (the contents of file) or throws SceneError at the offending character.
JsonValue parseJson(const std::string& text, const std::string& file);

}  // namespace paprsek
