// The plugin's error messages are per thread: a failure on one thread neither shows on
// nor clears another's, and each call's message is its own (cleared by success).
#include <gtest/gtest.h>

#include <string>
#include <thread>

#include "sgrl/sgrl.h"

namespace {

TEST(PluginErrors, MessagesArePerThreadAndClearedBySuccess) {
  sgrl_agent_def def;
  EXPECT_EQ(sgrl_agent_def_default(nullptr), SGRL_ERROR_INVALID_ARGUMENT);
  const std::string mine = sgrl_last_error();
  EXPECT_NE(mine.find("sgrl_agent_def_default"), std::string::npos) << mine;

  std::string otherBefore, otherAfter;
  std::thread other([&] {
    otherBefore = sgrl_last_error();  // a new thread starts with no message
    sgrl_world* world = nullptr;
    EXPECT_EQ(sgrl_world_create("/nonexistent/other.nav", &world), SGRL_ERROR_IO);
    otherAfter = sgrl_last_error();
  });
  other.join();
  EXPECT_EQ(otherBefore, "");
  EXPECT_NE(otherAfter.find("other.nav"), std::string::npos) << otherAfter;
  EXPECT_EQ(sgrl_last_error(), mine) << "the other thread's failure does not show here";

  EXPECT_EQ(sgrl_agent_def_default(&def), SGRL_OK);
  EXPECT_STREQ(sgrl_last_error(), "") << "a success clears the message";
}

TEST(PluginErrors, EveryStatusHasItsOwnText) {
  const sgrl_status all[] = {SGRL_OK,
                             SGRL_ERROR_INVALID_ARGUMENT,
                             SGRL_ERROR_IO,
                             SGRL_ERROR_BAD_ASSET,
                             SGRL_ERROR_STALE_HANDLE,
                             SGRL_ERROR_INTERNAL,
                             SGRL_ERROR_OUT_OF_MEMORY,
                             SGRL_ERROR_BUFFER_TOO_SMALL};
  for (sgrl_status a : all) {
    EXPECT_STRNE(sgrl_status_string(a), "unknown status");
    for (sgrl_status b : all) {
      if (a != b) {
        EXPECT_STRNE(sgrl_status_string(a), sgrl_status_string(b));
      }
    }
  }
}

}  // namespace
