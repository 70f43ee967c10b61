// libFuzzer target fuzz_light_pass (SCIAGRAPH_FUZZ, scripts/fuzz.sh): see fuzz_entries.h.
// With SCIAGRAPH_FUZZ_DESCRIBE set, every input's decoded scene is printed to stderr as a scene
// file (`fuzz_light_pass crash-… 2> scene.json`, then `sciagraph shadows scene.json`).
#include "fuzz_entries.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (std::getenv("SCIAGRAPH_FUZZ_DESCRIBE"))
    std::fputs(sciagraph::fuzz::describe_light_pass_input(data, size).c_str(), stderr);
  return sciagraph::fuzz::run_or_abort(sciagraph::fuzz::fuzz_light_pass_one, data, size);
}
