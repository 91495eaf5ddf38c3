#include "tests/test_support.h"

namespace pss::test {

std::string source_path(const std::string& relative) { return std::string(PSSRAY_SOURCE_DIR) + "/" + relative; }

}  // namespace pss::test
