// libFuzzer target fuzz_scene (SCIAGRAPH_FUZZ, scripts/fuzz.sh): see fuzz_entries.h.
#include "fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sciagraph::fuzz::run_or_abort(sciagraph::fuzz::fuzz_scene_one, data, size);
}
