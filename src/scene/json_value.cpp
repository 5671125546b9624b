#include "scene/json_value.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <iterator>

#include <simdjson.h>
#include <nlohmann/json.hpp>

namespace paprsek {

const JsonValue* JsonValue::find(std::string_view key) const {
    for (const JsonMember& m : members)
        if (m.key == key) return &m.value;
    return nullptr;
}

bool operator==(const JsonValue& a, const JsonValue& b) {
    if (a.kind != b.kind || a.loc.str() != b.loc.str()) return false;
    switch (a.kind) {
        case JsonValue::Kind::Null:
            return true;
        case JsonValue::Kind::Bool:
            return a.boolean == b.boolean;
        case JsonValue::Kind::Number:
            return std::memcmp(&a.number, &b.number, sizeof a.number) == 0 &&
                   a.integer == b.integer;
        case JsonValue::Kind::String:
            return a.string == b.string;
        case JsonValue::Kind::Array:
            return a.items == b.items;
        case JsonValue::Kind::Object:
            if (a.members.size() != b.members.size()) return false;
            for (size_t i = 0; i < a.members.size(); ++i)
                if (a.members[i].key != b.members[i].key ||
                    a.members[i].keyLoc.str() != b.members[i].keyLoc.str() ||
                    !(a.members[i].value == b.members[i].value))
                    return false;
            return true;
    }
    return false;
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

// simdjson's default depth limit, so that both paths accept the same documents.
constexpr std::size_t kMaxJsonNesting = 1024;

class LocatingSax : public nlohmann::json_sax<nlohmann::json> {
  public:
    LocatingSax(std::string_view text, const std::string& file, const char** last)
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
        // The tree is walked, compared and freed by recursion: a depth that input could drive
        // past the stack is refused at the bracket that passes it (the fast path's limit too).
        if (stack_.size() >= kMaxJsonNesting)
            throw SceneError(j.loc, "malformed JSON: arrays and objects nested deeper than " +
                                        std::to_string(kMaxJsonNesting) + " levels");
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
    std::string_view text_;
    std::shared_ptr<const std::string> file_;
    const char** last_;
    std::vector<size_t> lineStarts_;
    std::vector<Frame> stack_;
    std::string pendingKey_;
    SourceLoc pendingKeyLoc_;
};

}  // namespace

JsonValue parseJsonCarefully(std::string_view text, const std::string& file) {
    if (text.empty()) throw SceneError(SourceLoc{file, 1, 1}, "malformed JSON: the file is empty");
    const char* last = nullptr;
    LocatingSax sax(text, file, &last);
    TrackingIterator begin{text.data(), &last}, end{text.data() + text.size(), &last};
    nlohmann::json::sax_parse(begin, end, &sax);
    return std::move(sax.root);
}

namespace {

namespace od = simdjson::ondemand;

// The fast path declines: the careful path reads the text again and says why.
struct Decline {};

// Line and column of a place in the text, counted forward from the last place asked for: the fast
// path asks in document order, so the whole text is scanned for line breaks once.
class Locator {
  public:
    Locator(const char* text, std::size_t size, const std::string& file)
        : text_(text), size_(size), file_(std::make_shared<const std::string>(file)) {}

    SourceLoc at(const char* p) {
        std::size_t offset = std::size_t(p - text_);
        if (offset > size_) throw Decline{};
        if (offset < pos_) pos_ = lineStart_ = 0, line_ = 1;
        while (const void* nl = std::memchr(text_ + pos_, '\n', offset - pos_)) {
            ++line_;
            pos_ = lineStart_ = std::size_t(static_cast<const char*>(nl) - text_) + 1;
        }
        pos_ = offset;
        return SourceLoc{file_, line_, int(offset - lineStart_ + 1)};
    }

  private:
    const char* text_;
    std::size_t size_;
    std::shared_ptr<const std::string> file_;
    std::size_t pos_ = 0, lineStart_ = 0;
    int line_ = 1;
};

// A string's raw text runs from just past its opening quote to the first unescaped quote. True,
// with the text in `out`, when it needs no unescaping; false when it has a backslash. Control
// characters are refused (the fast path declines) as the careful path refuses them.
bool plainString(const char* raw, std::string_view& out) {
    const char* p = raw;
    for (;; ++p) {
        const unsigned char c = static_cast<unsigned char>(*p);
        if (c == '"') break;
        if (c == '\\') return false;
        if (c < 0x20) throw Decline{};
    }
    out = std::string_view(raw, std::size_t(p - raw));
    return true;
}

void checkEscapedString(const char* raw) {
    for (const char* p = raw;; ++p) {
        const unsigned char c = static_cast<unsigned char>(*p);
        if (c == '\\') {
            ++p;
            continue;
        }
        if (c == '"') return;
        if (c < 0x20) throw Decline{};
    }
}

// Whether the last of the first n members repeats the key of an earlier one (the careful path
// names the error).
bool repeatsKey(const std::vector<JsonMember>& members, std::size_t n) {
    for (std::size_t i = 0; i + 1 < n; ++i)
        if (members[i].key == members[n - 1].key) return true;
    return false;
}

// Whether a number's text (from its first character) starts "0." or "-0." and has more than 19
// digits before its exponent: where simdjson 3.0.1 leaves its fast number path and misreads.
bool longMantissa(const char* p) {
    if (*p == '-') ++p;
    if (p[0] != '0' || p[1] != '.') return false;
    int digits = 0;
    for (;; ++p) {
        const char c = *p;
        if (c >= '0' && c <= '9')
            ++digits;
        else if (c != '-' && c != '+' && c != '.')
            break;
    }
    return digits > 19;
}

class FastFiller {
  public:
    explicit FastFiller(Locator& locate) : locate_(locate) {}

    // Fills dst from v, reusing dst's storage (its strings and vectors keep their capacity).
    // `depth` counts the arrays and objects around v (the root object is 1): past the limit the
    // fast path declines, and the careful one names the bracket.
    void fill(JsonValue& dst, od::value v, std::size_t depth = 1) {
        const char* start = v.raw_json_token().data();
        dst.loc = locate_.at(start);
        const od::json_type type = v.type().value();
        switch (type) {
            case od::json_type::object: {
                if (depth >= kMaxJsonNesting) throw Decline{};
                dst.kind = JsonValue::Kind::Object;
                dst.items.clear();
                std::size_t n = 0;
                for (auto member : v.get_object()) {
                    od::field f;
                    if (std::move(member).get(f)) throw Decline{};
                    if (n == dst.members.size()) dst.members.emplace_back();
                    JsonMember& m = dst.members[n];
                    fillKey(m, f);
                    if (repeatsKey(dst.members, ++n)) throw Decline{};
                    fill(m.value, f.value(), depth + 1);
                }
                dst.members.resize(n);
                return;
            }
            case od::json_type::array: {
                if (depth >= kMaxJsonNesting) throw Decline{};
                dst.kind = JsonValue::Kind::Array;
                dst.members.clear();
                std::size_t n = 0;
                for (auto item : v.get_array()) {
                    if (n == dst.items.size()) dst.items.emplace_back();
                    fill(dst.items[n++], item.value(), depth + 1);
                }
                dst.items.resize(n);
                return;
            }
            default:
                break;
        }
        dst.items.clear();
        dst.members.clear();
        fillScalar(dst, v, type, start);
    }

    void fillKey(JsonMember& m, od::field& f) {
        const char* raw = f.key().raw();
        m.keyLoc = locate_.at(raw - 1);
        std::string_view plain;
        if (plainString(raw, plain)) {
            m.key.assign(plain);
        } else {
            checkEscapedString(raw);
            m.key.assign(f.unescaped_key().value());
        }
    }

  private:
    void fillScalar(JsonValue& dst, od::value& v, od::json_type type, const char* start) {
        switch (type) {
            case od::json_type::number: {
                dst.kind = JsonValue::Kind::Number;
                switch (v.get_number_type().value()) {
                    case od::number_type::signed_integer:
                        dst.number = double(v.get_int64().value());
                        dst.integer = true;
                        break;
                    case od::number_type::unsigned_integer:
                        dst.number = double(v.get_uint64().value());
                        dst.integer = true;
                        break;
                    case od::number_type::floating_point_number:
                        // simdjson 3.0.1 misreads a mantissa of more than 19 digits that starts
                        // "0." (0.2222222222222222222222 as 0.00086; found by fuzz_scene): such a
                        // number goes to the careful path, which reads it correctly rounded.
                        if (longMantissa(start)) throw Decline{};
                        dst.number = v.get_double().value();
                        dst.integer = false;
                        break;
                    default:
                        throw Decline{};
                }
                if (!std::isfinite(dst.number)) throw Decline{};
                return;
            }
            case od::json_type::string: {
                dst.kind = JsonValue::Kind::String;
                std::string_view plain;
                if (plainString(start + 1, plain)) {
                    // Consumed all the same: a value left unread is skipped by counting
                    // brackets, and the skip would pass over malformed text after it.
                    simdjson::ondemand::raw_json_string raw;
                    if (v.get_raw_json_string().get(raw)) throw Decline{};
                    dst.string.assign(plain);
                } else {
                    checkEscapedString(start + 1);
                    dst.string.assign(v.get_string().value());
                }
                return;
            }
            case od::json_type::boolean:
                dst.kind = JsonValue::Kind::Bool;
                dst.boolean = v.get_bool().value();
                return;
            case od::json_type::null:
                if (!v.is_null().value()) throw Decline{};
                dst.kind = JsonValue::Kind::Null;
                return;
            default:
                throw Decline{};
        }
    }

    Locator& locate_;
};

bool parseFast(const char* data, std::size_t size, std::size_t capacity, const std::string& file,
               JsonValue& root, const JsonArrayStream* stream) {
    Locator locate(data, size, file);
    FastFiller filler(locate);
    od::parser parser;
    // A UTF-8 byte-order mark is skipped (as the careful path skips it) but still counted in
    // the columns of the first line.
    const std::size_t bom = size >= 3 && std::memcmp(data, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;
    try {
        od::document doc =
            parser.iterate(simdjson::padded_string_view(data + bom, size - bom, capacity - bom));
        od::object object;
        if (doc.get_object().get(object)) return false;
        root = JsonValue{};
        root.kind = JsonValue::Kind::Object;
        // The opening brace: after a byte-order mark and white space, as the careful path counts.
        std::size_t open = bom;
        while (open < size && std::strchr(" \t\r\n", data[open]) && data[open]) ++open;
        root.loc = locate.at(data + open);
        JsonValue element;
        for (auto member : object) {
            od::field f;
            if (std::move(member).get(f)) return false;
            root.members.emplace_back();
            JsonMember& m = root.members.back();
            filler.fillKey(m, f);
            if (repeatsKey(root.members, root.members.size())) return false;
            od::value v = f.value();
            od::array array;
            if (stream && m.key == stream->key && v.type().value() == od::json_type::array &&
                !v.get_array().get(array)) {
                m.value.kind = JsonValue::Kind::Array;
                m.value.loc = locate.at(v.raw_json_token().data());
                // count_elements checks the array's structure and rewinds it.
                stream->begin(array.count_elements().value());
                for (auto item : array) {
                    filler.fill(element, item.value(), 2);  // in the array, in the root
                    stream->element(element);
                }
            } else {
                filler.fill(m.value, v);
            }
        }
        // Nothing but white space may follow the root object.
        const char* after = nullptr;
        if (!doc.current_location().get(after)) return false;
        return true;
    } catch (const simdjson::simdjson_error&) {
        return false;
    } catch (const Decline&) {
        return false;
    }
}

}  // namespace

bool parseJsonFast(std::string_view text, std::size_t readable, const std::string& file,
                   JsonValue& root, const JsonArrayStream* stream) {
    if (text.empty()) return false;
    if (readable >= text.size() + simdjson::SIMDJSON_PADDING)
        return parseFast(text.data(), text.size(), readable, file, root, stream);
    simdjson::padded_string padded(text);
    return parseFast(padded.data(), padded.size(), padded.size() + simdjson::SIMDJSON_PADDING, file,
                     root, stream);
}

JsonValue parseJson(const std::string& text, const std::string& file) {
    JsonValue root;
    if (parseJsonFast(text, text.capacity(), file, root)) return root;
    return parseJsonCarefully(text, file);
}

}  // namespace paprsek
