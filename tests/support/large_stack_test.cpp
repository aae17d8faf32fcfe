#include "ltl2cbf/support/large_stack.hpp"

#include <gtest/gtest.h>
#include <pthread.h>

#include "ltl2cbf/driver.hpp"

namespace ltl2cbf {
namespace {

TEST(LargeStack, RunsAndWaits) {
  int x = 0;
  run_with_large_stack([&] { x = 42; });
  EXPECT_EQ(x, 42);
  run_for_input(10, [&] { x = 7; });
  EXPECT_EQ(x, 7);
}

// A formula nested to the parser's limit, translated from a thread whose own
// stack (128 KiB) is far too small for the recursive descent.
TEST(LargeStack, DeepFormulasNeedNoLargeCallerStack) {
  struct Job {
    bool translated = false;
  } job;
  auto body = [](void* arg) -> void* {
    const std::string deep = std::string(999, '(') + "a" + std::string(999, ')');
    const SourceBuffer src("<formula>", deep);
    Diagnostics d;
    static_cast<Job*>(arg)->translated = driver::translate_formula(src, {0, deep.size()}, d).automaton.has_value();
    return nullptr;
  };
  pthread_attr_t attr;
  ASSERT_EQ(pthread_attr_init(&attr), 0);
  ASSERT_EQ(pthread_attr_setstacksize(&attr, 128 * 1024), 0);
  pthread_t thread;
  ASSERT_EQ(pthread_create(&thread, &attr, body, &job), 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
  EXPECT_TRUE(job.translated);
}

}  // namespace
}  // namespace ltl2cbf
