// libFuzzer target: PCD files (ascii, binary and binary_compressed bodies).
#include "tests/fuzz/fuzz_cloud.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return pss::fuzz::load_as(data, size, ".pcd"); }
