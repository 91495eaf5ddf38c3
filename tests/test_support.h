// Helpers shared by the tests: paths into the source tree.
#pragma once

#include <string>

namespace pss::test {

// Absolute path of a file in the source tree, e.g. source_path("samples/showcase.pss").
std::string source_path(const std::string& relative);

}  // namespace pss::test
