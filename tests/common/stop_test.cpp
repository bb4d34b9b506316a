// The one SIGINT/SIGTERM handler (common/stop.hpp): recorded inside a scope,
// the default action (the process ends) outside every scope.
#include "dcabot/common/stop.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace dcabot {
namespace {

TEST(StopHandler, ASignalInsideAScopeIsRecordedAndTheProcessGoesOn) {
  install_stop_handler();
  {
    StopScope scope;
    EXPECT_TRUE(stop_scope_open());
    EXPECT_EQ(stop_signal(), 0);
    std::raise(SIGTERM);
    EXPECT_EQ(stop_signal(), SIGTERM);
    EXPECT_TRUE(stop_flag().load());
    EXPECT_STREQ(stop_signal_name(stop_signal()), "SIGTERM");
  }
  EXPECT_FALSE(stop_scope_open());
  EXPECT_EQ(stop_signal(), SIGTERM);  // still readable after the scope (to report it)
  StopScope next;                     // a new outermost scope starts clear
  EXPECT_EQ(stop_signal(), 0);
  EXPECT_FALSE(stop_flag().load());
}

TEST(StopHandler, NestedScopesShareOneSignal) {
  install_stop_handler();
  StopScope outer;
  std::raise(SIGINT);
  {
    StopScope inner;  // the device's scope inside a run's: it must not clear the run's signal
    EXPECT_EQ(stop_signal(), SIGINT);
  }
  EXPECT_TRUE(stop_scope_open());
  outer.close();
  outer.close();  // idempotent
  EXPECT_FALSE(stop_scope_open());
}

TEST(StopHandlerDeathTest, OutsideEveryScopeASignalEndsTheProcess) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        install_stop_handler();
        std::raise(SIGTERM);
      },
      ::testing::KilledBySignal(SIGTERM), "");
  EXPECT_EXIT(
      {
        install_stop_handler();
        { StopScope scope; }  // closed again: the default action is back
        std::raise(SIGINT);
      },
      ::testing::KilledBySignal(SIGINT), "");
}

}  // namespace
}  // namespace dcabot
