#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
