// The host hooks (sgrl/hooks.h): a custom assert handler sees the failed condition, a
// custom log handler receives the runtime's messages, and null restores the defaults.
// SGRL_ASSERT is compiled in here even in release builds, so the test checks the macro
// itself; the runtime's own checks follow NDEBUG of its build.
#undef NDEBUG
#include "sgrl/detail/assert.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sgrl/detail/log.h"
#include "sgrl/hooks.h"

namespace sgrl {
namespace {

struct AssertCall {
  std::string condition;
  std::string file;
  int line = 0;
};
std::vector<AssertCall> assertCalls;

bool recordAndContinue(const char* condition, const char* file, int line) {
  assertCalls.push_back({condition, file, line});
  return false;  // continue: the test goes on past the failed check
}

struct LogCall {
  LogLevel level;
  std::string message;
};
std::vector<LogCall> logCalls;

void recordLog(LogLevel level, const char* message) { logCalls.push_back({level, message}); }

// Restores the default handlers whatever a test does.
class Hooks : public ::testing::Test {
 protected:
  void SetUp() override {
    assertCalls.clear();
    logCalls.clear();
  }
  void TearDown() override {
    setAssertHandler(nullptr);
    setLogHandler(nullptr);
  }
};

TEST_F(Hooks, CustomAssertHandlerGetsTheConditionTextFileAndLine) {
  setAssertHandler(&recordAndContinue);
  EXPECT_EQ(assertHandler(), &recordAndContinue);
  const int two = 2;
  SGRL_ASSERT(two + 2 == 4);  // holds: no call
  EXPECT_TRUE(assertCalls.empty());
  const int line = __LINE__ + 1;
  SGRL_ASSERT(two + 2 == 5);
  ASSERT_EQ(assertCalls.size(), 1u);
  EXPECT_EQ(assertCalls[0].condition, "two + 2 == 5");
  EXPECT_NE(assertCalls[0].file.find("hooks_test.cpp"), std::string::npos) << assertCalls[0].file;
  EXPECT_EQ(assertCalls[0].line, line);
}

TEST_F(Hooks, NullRestoresTheDefaultAssertHandler) {
  const AssertHandler original = assertHandler();
  ASSERT_NE(original, nullptr);
  setAssertHandler(&recordAndContinue);
  setAssertHandler(nullptr);
  EXPECT_EQ(assertHandler(), original);
}

TEST(HooksDeathTest, DefaultAssertHandlerPrintsTheConditionAndAborts) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(SGRL_ASSERT(1 + 1 == 3), "sgrl: assertion failed: 1 \\+ 1 == 3");
}

TEST_F(Hooks, CustomLogHandlerReceivesMessages) {
  setLogHandler(&recordLog);
  EXPECT_EQ(logHandler(), &recordLog);
  detail::log(LogLevel::Warning, "the first message");
  detail::log(LogLevel::Error, std::string("the second one"));
  ASSERT_EQ(logCalls.size(), 2u);
  EXPECT_EQ(logCalls[0].level, LogLevel::Warning);
  EXPECT_EQ(logCalls[0].message, "the first message");
  EXPECT_EQ(logCalls[1].level, LogLevel::Error);
  EXPECT_EQ(logCalls[1].message, "the second one");
}

TEST_F(Hooks, DefaultLogHandlerWritesToStderr) {
  setLogHandler(nullptr);
  ::testing::internal::CaptureStderr();
  detail::log(LogLevel::Warning, "something was dropped");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "sgrl warning: something was dropped\n");
  EXPECT_TRUE(logCalls.empty());
  EXPECT_STREQ(logLevelName(LogLevel::Error), "error");
}

}  // namespace
}  // namespace sgrl
