// A map_server map: the first byte says whether the rest is the PGM image (under a fixed YAML) or the
// YAML (its image maps/two_rooms.pgm). loadMapServerMap loads it or throws naming the file.
#include "fuzz_common.h"

#include "da_bsp_planner/core/world/map_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string yaml;
  if (data[0] & 1) {
    yaml = da_bsp_fuzz::writeInput(data + 1, size - 1, "map.yaml");
  } else {
    const std::string pgm = da_bsp_fuzz::writeInput(data + 1, size - 1, "map.pgm");
    const std::string text =
        "image: " + pgm + "\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    yaml = da_bsp_fuzz::writeInput(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), "fixed.yaml");
  }
  try {
    da_bsp::loadMapServerMap(yaml);
  } catch (const std::exception&) {
  }
  return 0;
}
