// The problem mapping (InputError kinds to HTTP statuses, RFC 9457 bodies) and numbers given
// as text, on their own.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/number_text.h"
#include "service/problem.h"

namespace lucent {
namespace {

TEST(Problem, EachInputErrorKindHasItsStatus) {
  EXPECT_EQ(problemFrom(InputError("/a", "x")).status, 400);
  EXPECT_EQ(problemFrom(InputError("/a", "x", InputErrorKind::TooLarge)).status, 413);
  EXPECT_EQ(problemFrom(InputError("/a", "x", InputErrorKind::Unrenderable)).status, 422);
}

TEST(Problem, TheBodyCarriesEveryPointer) {
  const nlohmann::json body =
      nlohmann::json::parse(problemJson(problemFrom(InputError(std::vector<Problem>{{"/lights/0", "bad"}, {"/output", "worse"}}))));
  EXPECT_EQ(body["status"], 400);
  EXPECT_EQ(body["type"], "https://lucent.dev/problems/400");
  ASSERT_EQ(body["errors"].size(), 2u);
  EXPECT_EQ(body["errors"][1]["pointer"], "/output");
  EXPECT_EQ(body["errors"][1]["message"], "worse");
}

TEST(Problem, InvalidUtf8IsReplacedNotAnError) {
  const std::string broken = "quoted \xff\xfe bytes";
  EXPECT_NO_THROW(nlohmann::json::parse(problemJson(problem(400, broken))));
}

TEST(NumberText, TheWholeTextMustBeTheNumberInItsRange) {
  EXPECT_EQ(parseInteger("--n", "42", 1, 100), 42u);
  for (const char* bad : {"", "4x", "x4", "-1", "0", "101", "1e2", " 5", "99999999999999999999999"})
    EXPECT_THROW(parseInteger("--n", bad, 1, 100), InputError) << bad;
  EXPECT_EQ(finiteNumber("0.25"), 0.25);
  EXPECT_EQ(finiteNumber("-1e-3"), -1e-3);
  for (const char* bad : {"", "nan", "inf", "1e999", "0.5x", " 0.5", "x"}) EXPECT_EQ(finiteNumber(bad), std::nullopt) << bad;
}

TEST(NumberText, TheErrorNamesTheFlagAndTheRange) {
  try {
    parseInteger("--workers", "0", 1, 256);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems()[0].pointer, "--workers");
    EXPECT_NE(std::string(e.what()).find("1 to 256"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lucent
