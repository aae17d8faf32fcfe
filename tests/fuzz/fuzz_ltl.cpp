// libFuzzer harness: the LTL parser and translator (ltl2cbf translate -f).
// Build: cmake --preset fuzz && cmake --build build-fuzz; run: build-fuzz/tests/fuzz/fuzz_ltl tests/fuzz/corpus/ltl
#include <cstddef>
#include <cstdint>
#include <string>

#include "ltl2cbf/driver.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ltl2cbf;
  const SourceBuffer source("<fuzz>", std::string(reinterpret_cast<const char*>(data), size));
  Diagnostics diagnostics;
  automata::TranslateOptions options;
  options.max_work = 20'000'000;  // the limit is tested elsewhere; here, executions per second
  const driver::Translation t = driver::translate_formula(source, {0, size}, diagnostics, options);
  // Every run ends with an automaton or an error, never both missing.
  if (!t.automaton && !diagnostics.has_errors()) __builtin_trap();
  (void)format_diagnostics(diagnostics);
  return 0;
}
