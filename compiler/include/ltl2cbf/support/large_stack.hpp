// Deeply nested input (a formula nested 1000 levels, the limit the parsers
// enforce) needs about 1.5 KiB of stack per level in the recursive-descent
// parsers, more under sanitizers: more than a caller's thread may have (a
// secondary thread can have 512 KiB). Long inputs are therefore processed on
// a thread of our own with a stack of known size.
#pragma once

#include <cstddef>
#include <functional>

namespace ltl2cbf {

/// Stack given to long inputs: enough for the parsers' depth limits with
/// sanitizer frames.
inline constexpr std::size_t kLargeStackBytes = std::size_t{256} << 20;
/// Inputs up to this many bytes cannot nest deeply enough to need it.
inline constexpr std::size_t kSmallInputBytes = 256;

/// Runs `f` to completion on a thread with a `bytes` stack (or in place when
/// already on such a thread, or when no thread can be created). `f` must not
/// throw.
void run_with_large_stack(const std::function<void()>& f, std::size_t bytes = kLargeStackBytes);

/// run_with_large_stack for inputs longer than kSmallInputBytes, else f() in place.
inline void run_for_input(std::size_t input_bytes, const std::function<void()>& f) {
  if (input_bytes <= kSmallInputBytes)
    f();
  else
    run_with_large_stack(f);
}

}  // namespace ltl2cbf
