// A world YAML (its maps/ beside it are the shipped ones): loadWorld loads it or throws naming the
// file and the field; nothing else.
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = da_bsp_fuzz::writeInput(data, size, "world.yaml");
  try {
    da_bsp::loadWorld(path);
  } catch (const std::exception&) {
  }
  return 0;
}
