// Fuzz target: a behaviour file through `activa check` (schema, parser, compiler, set checks)
// against the registered components. Must never crash, hang or blow up memory.
#include <cstddef>
#include <cstdint>

#include "engine/language/behavior_check.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const activa::CheckedSet set = activa::check_behaviors({{"fuzz.yaml", activa::fuzz::text_of(data, size)}});
  (void)activa::to_text(set.diagnostics);  // formatting the findings is part of checking
  (void)activa::to_json(set.diagnostics);
  return 0;
}
