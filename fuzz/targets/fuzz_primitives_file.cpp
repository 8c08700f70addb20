// A primitives YAML: loadPrimitives loads it or throws naming the file and the field.
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = da_bsp_fuzz::writeInput(data, size, "primitives.yaml");
  try {
    for (const da_bsp::Primitive& a : da_bsp::loadPrimitives(path))
      for (const Eigen::VectorXd& s : a.steps)
        if (!s.allFinite()) std::abort();
  } catch (const std::exception&) {
  }
  return 0;
}
