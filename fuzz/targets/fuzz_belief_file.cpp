// A belief YAML (initial_components): loadBelief gives a valid belief or throws naming the field.
#include "fuzz_common.h"

#include "da_bsp_planner/core/belief/belief_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = da_bsp_fuzz::writeInput(data, size, "belief.yaml");
  try {
    da_bsp::Gmm g = da_bsp::loadBelief(path, 1);
    da_bsp::normalize(g);
    da_bsp_fuzz::requireValid(g);
  } catch (const std::exception&) {
  }
  return 0;
}
