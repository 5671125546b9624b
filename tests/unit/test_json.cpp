// The located JSON reader: every value and key knows its line and column.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace paprsek
