// libFuzzer target: PLY files, ASCII and binary (one target: the header says which).
#include "tests/fuzz/fuzz_cloud.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return pss::fuzz::load_as(data, size, ".ply"); }
