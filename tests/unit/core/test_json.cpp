#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/Error.hpp"
#include "core/Json.hpp"

namespace oversea {
namespace {

TEST(Json, ObjectsKeepInsertionOrderAndReplaceInPlace) {
  Json j = Json::object();
  j["status"] = "ok";
  j["steps"] = 3;
  j["status"] = "done";
  EXPECT_EQ(j.dump(0), R"({"status":"done","steps":3})");
  EXPECT_TRUE(j.contains("steps"));
  EXPECT_FALSE(j.contains("time"));
}

TEST(Json, NumbersRoundTripAndNonFiniteBecomesNull) {
  Json a = Json::array();
  a.push_back(0.1);
  a.push_back(1e-300);
  a.push_back(std::numeric_limits<double>::quiet_NaN());
  a.push_back(-std::numeric_limits<double>::infinity());
  a.push_back(true);
  a.push_back(nullptr);
  EXPECT_EQ(a.dump(0), "[0.1,1e-300,null,null,true,null]");
}

TEST(Json, StringsAreEscaped) {
  Json j = Json::object();
  j["msg"] = std::string("a \"quoted\"\\ line\nnext\x01");
  EXPECT_EQ(j.dump(0), R"({"msg":"a \"quoted\"\\ line\nnext\u0001"})");
}

TEST(Json, IndentedOutputNests) {
  Json j = Json::object();
  j["grids"]["sphere"]["cells"] = 10;
  EXPECT_EQ(j.dump(2),
            "{\n  \"grids\": {\n    \"sphere\": {\n      \"cells\": 10\n    }\n  }\n}\n");
}

}  // namespace
}  // namespace oversea

namespace oversea {
namespace {

TEST(JsonParse, ReadsWhatDumpWrites) {
  Json j = Json::object();
  j["name"] = "ghia \"1982\"";
  j["values"] = Json::array();
  j["values"].push_back(1.5);
  j["values"].push_back(-2e-3);
  j["nested"]["ok"] = true;
  const Json back = Json::parse(j.dump(2), "test.json");
  EXPECT_EQ(back.dump(0), j.dump(0));
  EXPECT_EQ(back.at("name").string(), "ghia \"1982\"");
  EXPECT_DOUBLE_EQ(back.at("values").array_items()[1].number(), -2e-3);
}

TEST(JsonParse, SyntaxErrorNamesSourceAndLine) {
  try {
    Json::parse("{\n  \"a\": [1, 2,\n  \"b\" 3\n}", "ref.json");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ref.json:3:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Json::parse("{} extra", "x.json"), InputError);
  EXPECT_THROW(Json::parse("{\"a\": 1}", "x.json").at("b"), InputError);
}

}  // namespace
}  // namespace oversea
