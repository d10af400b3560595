// compose-frames beyond its spec: params it cannot take are refused with a message that names them, and the
// two questions it asks (⁰R₂, or p⁰ from p²) both come out of "ask": "random", each graded with its own
// answer type.
#include <gtest/gtest.h>

#include <string>

#include "exercise_spec.hpp"

using namespace rot;
using namespace rot::exercise;
using namespace rot::exercise::spec;

namespace {
std::string seedNumber(int n) { return seedToHex(deriveSeed("compose-frames-test", "student", "e", n)); }

std::string messageOf(const Json& params) {
  try {
    generate("compose-frames", params, seedNumber(0));
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ComposeFrames, RefusesParamsItCannotTakeWithAMessage) {
  EXPECT_NE(messageOf({{"ask", "both"}}).find("ask must be \"matrix\", \"point\" or \"random\""),
            std::string::npos);
  EXPECT_NE(messageOf({{"angleStepDeg", 180}}).find("below 180"), std::string::npos);
  EXPECT_NE(messageOf({{"angleStepDeg", 7}}).find("must divide 180"), std::string::npos);
  EXPECT_EQ(messageOf({{"angleStepDeg", 45}, {"ask", "point"}}), "");
}

TEST(ComposeFrames, RandomAsksBothQuestionsEachWithItsAnswerType) {
  int matrices = 0, points = 0;
  for (int n = 0; n < 400; ++n) {
    const Json v = generate("compose-frames", Json::object(), seedNumber(n));
    const std::string type = v["answer"]["type"];
    if (type == "matrix") {
      ++matrices;
      EXPECT_EQ(v["answer"]["fields"], 9);
      EXPECT_FALSE(v["values"].contains("p"));
    } else {
      ++points;
      EXPECT_EQ(type, "vector");
      EXPECT_EQ(v["answer"]["fields"], 3);
      EXPECT_TRUE(v["values"].contains("p"));
    }
  }
  EXPECT_GT(matrices, 120);
  EXPECT_GT(points, 120);
}
