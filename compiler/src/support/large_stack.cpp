#include "ltl2cbf/support/large_stack.hpp"

#include <pthread.h>

namespace ltl2cbf {
namespace {

thread_local bool on_large_stack = false;  // not state of a computation: which thread this is

void* trampoline(void* arg) {
  on_large_stack = true;
  (*static_cast<const std::function<void()>*>(arg))();
  return nullptr;
}

}  // namespace

void run_with_large_stack(const std::function<void()>& f, std::size_t bytes) {
  if (on_large_stack) return f();
  pthread_attr_t attr;
  pthread_t thread;
  bool started = pthread_attr_init(&attr) == 0;
  started = started && pthread_attr_setstacksize(&attr, bytes) == 0 &&
            pthread_create(&thread, &attr, trampoline, const_cast<std::function<void()>*>(&f)) == 0;
  pthread_attr_destroy(&attr);
  if (!started) return f();  // no thread to be had: the caller's stack it is
  pthread_join(thread, nullptr);
}

}  // namespace ltl2cbf
