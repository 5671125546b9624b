#include "scene/json_value.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>

#include <nlohmann/json.hpp>

namespace paprsek {

const JsonValue* JsonValue::find(const std::string& key) const {
    for (const JsonMember& m : members)
        if (m.key == key) return &m.value;
    return nullptr;
}

const char* JsonValue::kindName(Kind k) {
    switch (k) {
        case Kind::Null:
            return "null";
        case Kind::Bool:
            return "a boolean";
        case Kind::Number:
            return "a number";
        case Kind::String:
            return "a string";
        case Kind::Array:
            return "an array";
        default:
            return "an object";
    }
}

namespace {

// An input iterator over the text that remembers the last character nlohmann's lexer read: at
// each SAX event that character lies at or just past the end of the token just scanned.
struct TrackingIterator {
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    const char* p = nullptr;
    const char** last = nullptr;

    const char& operator*() const {
        *last = p;
        return *p;
    }
    TrackingIterator& operator++() {
        ++p;
        return *this;
    }
    TrackingIterator operator++(int) {
        TrackingIterator old = *this;
        ++p;
        return old;
    }
    bool operator==(const TrackingIterator& o) const { return p == o.p; }
    bool operator!=(const TrackingIterator& o) const { return p != o.p; }
};

class LocatingSax : public nlohmann::json_sax<nlohmann::json> {
  public:
    LocatingSax(const std::string& text, const std::string& file, const char** last)
        : text_(text), file_(std::make_shared<const std::string>(file)), last_(last) {
        lineStarts_.push_back(0);
        for (size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') lineStarts_.push_back(i + 1);
    }

    JsonValue root;

    bool null() override { return scalar(JsonValue{}); }
    bool boolean(bool v) override {
        JsonValue j;
        j.kind = JsonValue::Kind::Bool;
        j.boolean = v;
        return scalar(std::move(j));
    }
    bool number_integer(number_integer_t v) override { return number(double(v), true); }
    bool number_unsigned(number_unsigned_t v) override { return number(double(v), true); }
    bool number_float(number_float_t v, const string_t&) override { return number(v, false); }
    bool string(string_t& v) override {
        JsonValue j;
        j.kind = JsonValue::Kind::String;
        j.string = std::move(v);
        j.loc = locAt(stringStart());
        return add(std::move(j));
    }
    bool binary(binary_t&) override { return false; }
    bool start_object(std::size_t) override { return open(JsonValue::Kind::Object); }
    bool key(string_t& k) override {
        pendingKey_ = std::move(k);
        pendingKeyLoc_ = locAt(stringStart());
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(JsonValue::Kind::Array); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string&,
                     const nlohmann::detail::exception& ex) override {
        // nlohmann's message: "[json.exception.parse_error.101] parse error at line L, column C:
        // <what>"; keep <what>, the location comes from the character last read.
        std::string what = ex.what();
        auto colon = what.find(": ");
        if (colon != std::string::npos) what = what.substr(colon + 2);
        auto bracket = what.find("] ");  // messages without a location keep their tag
        if (what.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
            what = what.substr(bracket + 2);
        // The offending token: a number or literal was read one past its end, a string through
        // its closing quote, anything else is the character last read.
        size_t offset = current();
        if (what.find("unexpected number literal") != std::string::npos ||
            what.find("unexpected true literal") != std::string::npos ||
            what.find("unexpected false literal") != std::string::npos ||
            what.find("unexpected null literal") != std::string::npos)
            offset = scalarStart();
        else if (what.find("unexpected string literal") != std::string::npos)
            offset = stringStart();
        else if (what.find("unexpected end of input") != std::string::npos)
            offset = text_.size();
        else if (what.find("number overflow") != std::string::npos)
            throw SceneError(locAt(scalarStart()), "number is not finite (" + what + ")");
        throw SceneError(locAt(std::min(offset, text_.size())), "malformed JSON: " + what);
    }

  private:
    bool number(double v, bool isInteger) {
        JsonValue j;
        j.kind = JsonValue::Kind::Number;
        j.number = v;
        j.integer = isInteger;
        j.loc = locAt(scalarStart());
        if (!std::isfinite(v)) throw SceneError(j.loc, "number is not finite");
        return add(std::move(j));
    }
    bool scalar(JsonValue j) {
        j.loc = locAt(scalarStart());
        return add(std::move(j));
    }
    bool open(JsonValue::Kind kind) {
        JsonValue j;
        j.kind = kind;
        j.loc = locAt(current());
        stack_.push_back({std::move(j), std::move(pendingKey_), pendingKeyLoc_});
        return true;
    }
    bool close() {
        Frame f = std::move(stack_.back());
        stack_.pop_back();
        pendingKey_ = std::move(f.key);
        pendingKeyLoc_ = f.keyLoc;
        return add(std::move(f.value));
    }
    bool add(JsonValue j) {
        if (stack_.empty()) {
            root = std::move(j);
            return true;
        }
        JsonValue& parent = stack_.back().value;
        if (parent.kind == JsonValue::Kind::Array) {
            parent.items.push_back(std::move(j));
        } else {
            for (const JsonMember& m : parent.members)
                if (m.key == pendingKey_)
                    throw SceneError(pendingKeyLoc_, "duplicate key \"" + pendingKey_ + "\"");
            parent.members.push_back({std::move(pendingKey_), pendingKeyLoc_, std::move(j)});
        }
        return true;
    }

    size_t current() const { return *last_ ? size_t(*last_ - text_.data()) : 0; }
    // The last character read is the closing quote: walk back to the opening quote, skipping
    // escaped quotes (an odd number of backslashes before them).
    size_t stringStart() const {
        size_t p = current();
        while (p > 0) {
            --p;
            if (text_[p] != '"') continue;
            size_t backslashes = 0;
            while (p >= backslashes + 1 && text_[p - backslashes - 1] == '\\') ++backslashes;
            if (backslashes % 2 == 0) return p;
        }
        return 0;
    }
    // Numbers are read one character past their end; literals end exactly.
    size_t scalarStart() const {
        auto tokenChar = [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-';
        };
        size_t p = std::min(current(), text_.size() - 1);
        if (!tokenChar(text_[p]) && p > 0) --p;
        while (p > 0 && tokenChar(text_[p - 1])) --p;
        return p;
    }
    SourceLoc locAt(size_t offset) const {
        auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
        size_t line = size_t(it - lineStarts_.begin());
        size_t col = offset - lineStarts_[line - 1] + 1;
        return SourceLoc{file_, int(line), int(col)};
    }

    struct Frame {
        JsonValue value;
        std::string key;
        SourceLoc keyLoc;
    };
    const std::string& text_;
    std::shared_ptr<const std::string> file_;
    const char** last_;
    std::vector<size_t> lineStarts_;
    std::vector<Frame> stack_;
    std::string pendingKey_;
    SourceLoc pendingKeyLoc_;
};

}  // namespace

JsonValue parseJson(const std::string& text, const std::string& file) {
    if (text.empty()) throw SceneError(SourceLoc{file, 1, 1}, "malformed JSON: the file is empty");
    const char* last = nullptr;
    LocatingSax sax(text, file, &last);
    TrackingIterator begin{text.data(), &last}, end{text.data() + text.size(), &last};
    nlohmann::json::sax_parse(begin, end, &sax);
    return std::move(sax.root);
}

}  // namespace paprsek
