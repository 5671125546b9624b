// The located JSON reader: every value and key knows its line and column.
#include <gtest/gtest.h>

#include <cstdlib>

#include <string>
#include <vector>

#include "scene/json_value.h"

namespace paprsek {
namespace {

TEST(Json, ValuesAndKeysCarryTheirLocation) {
    std::string text =
        "{\n  \"a\": 12.5,\n  \"bb\": [true, \"x\\\"y\", null],\n  \"c\": {\"d\": -3}\n}";
    JsonValue v = parseJson(text, "f.json");
    ASSERT_EQ(v.kind, JsonValue::Kind::Object);
    EXPECT_EQ(v.loc.str(), "f.json:1:1");
    ASSERT_EQ(v.members.size(), 3u);
    EXPECT_EQ(v.members[0].keyLoc.str(), "f.json:2:3");
    EXPECT_EQ(v.members[0].value.loc.str(), "f.json:2:8");
    EXPECT_DOUBLE_EQ(v.members[0].value.number, 12.5);
    EXPECT_FALSE(v.members[0].value.integer);
    const JsonValue& arr = v.members[1].value;
    EXPECT_EQ(arr.loc.str(), "f.json:3:9");
    ASSERT_EQ(arr.items.size(), 3u);
    EXPECT_EQ(arr.items[0].loc.str(), "f.json:3:10");
    EXPECT_EQ(arr.items[1].loc.str(), "f.json:3:16");  // the escaped quote does not confuse it
    EXPECT_EQ(arr.items[1].string, "x\"y");
    EXPECT_EQ(arr.items[2].loc.str(), "f.json:3:24");
    const JsonValue* d = v.members[2].value.find("d");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->loc.str(), "f.json:4:14");
    EXPECT_TRUE(d->integer);
}

TEST(Json, NumberAtTheEndOfTheFile) {
    JsonValue v = parseJson("  42", "f.json");
    EXPECT_EQ(v.loc.str(), "f.json:1:3");
}

void expectError(const std::string& text, const std::string& where, const std::string& what) {
    try {
        parseJson(text, "f.json");
        FAIL() << "no error for " << text;
    } catch (const SceneError& e) {
        EXPECT_EQ(e.loc().str(), where) << e.what();
        EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
}

TEST(Json, MalformedInputNamesTheOffendingCharacter) {
    expectError("{\n  \"a\": 1,\n  \"b\" 2\n}", "f.json:3:7", "malformed JSON");
    expectError("{\"a\": [1, 2}", "f.json:1:12", "malformed JSON");
    expectError("", "f.json:1:1", "empty");
    expectError("{\"a\": 1e999}", "f.json:1:7", "not finite");
    expectError("{\"a\": 1,\n \"a\": 2}", "f.json:2:2", "duplicate key");
}

// Long mantissas read correctly rounded whichever path reads them (simdjson 3.0.1's fast path
// read 0.2222222222222222222222 as 0.00086; found by fuzz_scene): each equals strtod's value.
TEST(Json, LongMantissasReadAsStrtodReadsThem) {
    for (const char* n :
         {"0.2222222222222222222222", "-0.9999999999999999999999", "0.22222222222222222222e2",
          "12.222222222222222222222", "0.123456789012345678901234567890123456789", "1.5", "0.25"}) {
        SCOPED_TRACE(n);
        const JsonValue v = parseJson(std::string("{\"a\": ") + n + "}", "f.json");
        ASSERT_EQ(v.members.size(), 1u);
        EXPECT_EQ(v.members[0].value.number, std::strtod(n, nullptr));
    }
}

// Nesting is bounded: the tree is freed and compared by recursion, so a file of 200,000 brackets
// (which once overflowed the stack) is refused at the bracket past the limit, on both paths.
TEST(Json, NestingPastTheLimitIsRefusedWhereItPassesIt) {
    const std::string deep = std::string(200000, '[') + std::string(200000, ']');
    expectError(deep, "f.json:1:1025", "nested deeper than 1024 levels");
    expectError("{\"a\": " + std::string(1100, '[') + std::string(1100, ']') + "}", "f.json:1:1030",
                "nested deeper than 1024 levels");
    // At the limit both paths still read it, to the same tree.
    const std::string most = "{\"a\": " + std::string(1023, '[') + std::string(1023, ']') + "}";
    EXPECT_EQ(parseJson(most, "f.json"), parseJsonCarefully(most, "f.json"));
}

// The fast path (simdjson) and the careful one (nlohmann) must build the same tree with the same
// locations wherever the fast one accepts; wherever it declines, the careful one names the error.
const char* const kAgreeing[] = {
    "{}",
    "  {\"a\": []}  \n",
    "{\"a\": 12.5, \"bb\": [true, false, null, \"x\\\"y\"], \"c\": {\"d\": -3}}",
    "{\r\n  \"crlf\": 1,\r\n  \"n\": [1,\r\n 2]\r\n}",
    "{\"big\": 18446744073709551615, \"neg\": -9223372036854775808, \"e\": 1e300}",
    "{\"zero\": 0, \"negzero\": -0, \"negzerof\": -0.0, \"tiny\": 1e-320, \"under\": 1e-400}",
    "{\"esc\\u00e9key\": \"caf\\u00e9 \\ud83d\\ude00 \\n\\t\\/\"}",
    "{\"utf8\": \"\xc5\xbelu\xc5\xa5ou\xc4\x8dk\xc3\xbd k\xc5\xaf\xc5\x88\"}",
    "\xEF\xBB\xBF{\"bom\": 1}",
    "{\"deep\": [[[[[[[[[[{\"x\": [1, {\"y\": {}}]}]]]]]]]]]]}",
    "{\"f\": 0.30000000000000004, \"g\": 123456789012345678, \"h\": 1E2, \"i\": 5e-1}",
};

TEST(Json, FastAndCarefulPathsBuildTheSameTree) {
    for (const char* text : kAgreeing) {
        SCOPED_TRACE(text);
        const std::string t = text;
        JsonValue fast;
        ASSERT_TRUE(parseJsonFast(t, t.capacity(), "f.json", fast));
        JsonValue careful = parseJsonCarefully(t, "f.json");
        EXPECT_TRUE(fast == careful);
        // The comparison sees a moved location.
        if (!careful.members.empty()) {
            JsonValue moved = careful;
            moved.members.back().keyLoc.column += 1;
            EXPECT_FALSE(fast == moved);
        }
    }
}

TEST(Json, FastPathDeclinesWhatTheCarefulPathRefuses) {
    const char* const refused[] = {
        // Malformed text right after a string read in place (such a string is still consumed:
        // a value left unread is skipped by counting brackets, and the scene fuzzer found a
        // file, tests/fuzz/regressions/scene, whose error that skip passed over).
        "{\"a\": \"x\": 1}",
        "{\"a\": \"x\" \"y\"}",
        "{\"a\": {\"b\": \"c\"]}",
        "{\"a\": [\"x\" : 1]}",
        "{\"a\": 1,}",
        "{\"a\": [1,]}",
        "{\"a\": 01}",
        "{\"a\": 1} x",
        "{\"a\": 1e999}",
        "{\"a\": \"x\ty\"}",
        "{\"a\": \"\\ud800\"}",
        "{\"a\": 1, \"a\": 2}",
        "{\"a\": {\"b\": 1, \"b\": 1}}",
        "{\"a\": 123456789012345678901234567890}",
        "{\"a\" 1}",
        "{\"a\": tru}",
        "{\"a\": \"\xff\"}",
        "[1, 2]",
        "{\"a\": [1, 2}",
    };
    for (const char* text : refused) {
        SCOPED_TRACE(text);
        const std::string t = text;
        JsonValue fast;
        EXPECT_FALSE(parseJsonFast(t, t.capacity(), "f.json", fast));
        bool carefulRefuses = false;
        try {
            parseJsonCarefully(t, "f.json");
        } catch (const SceneError&) {
            carefulRefuses = true;
        }
        // A big integer and a root array are well-formed: the careful path reads them.
        if (t != "[1, 2]" && t.find("1234567890123456789012") == std::string::npos) {
            EXPECT_TRUE(carefulRefuses);
        }
    }
}

TEST(Json, FastPathStreamsOneArrayAndKeepsItsPlace) {
    const std::string text =
        "{\"a\": 1,\n \"list\": [{\"x\": 1}, {\"x\": 2},\n  {\"x\": 3}], \"z\": 0}";
    std::vector<std::string> seen;
    size_t announced = 0;
    JsonArrayStream stream;
    stream.key = "list";
    stream.begin = [&](size_t n) { announced = n; };
    stream.element = [&](const JsonValue& v) {
        seen.push_back(v.loc.str() + "=" + std::to_string(int(v.find("x")->number)));
    };
    JsonValue root;
    ASSERT_TRUE(parseJsonFast(text, text.capacity(), "f.json", root, &stream));
    EXPECT_EQ(announced, 3u);
    EXPECT_EQ(seen, (std::vector<std::string>{"f.json:2:11=1", "f.json:2:21=2", "f.json:3:3=3"}));
    ASSERT_EQ(root.members.size(), 3u);
    EXPECT_EQ(root.members[1].key, "list");
    EXPECT_EQ(root.members[1].value.kind, JsonValue::Kind::Array);
    EXPECT_TRUE(root.members[1].value.items.empty());
    EXPECT_EQ(root.members[1].value.loc.str(), "f.json:2:10");
    EXPECT_EQ(root.members[2].keyLoc.str(), "f.json:3:14");
}

}  // namespace
}  // namespace paprsek
