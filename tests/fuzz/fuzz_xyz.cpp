// libFuzzer target: XYZ text point lists.
#include "tests/fuzz/fuzz_cloud.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return pss::fuzz::load_as(data, size, ".xyz"); }
