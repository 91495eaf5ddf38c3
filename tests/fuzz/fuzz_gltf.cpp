// libFuzzer target: glTF (JSON) and GLB (binary): an input starting with the GLB magic "glTF"
// is loaded as .glb, any other as .gltf, so one corpus mutates both.
#include <cstring>

#include "tests/fuzz/fuzz_cloud.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  return pss::fuzz::load_as(data, size, glb ? ".glb" : ".gltf");
}
