// Helpers shared by the tests: paths into the source tree and the temporary folder.
#pragma once

#include <string>

namespace pss::test {

// Absolute path of a file in the source tree, e.g. source_path("samples/showcase.pss").
std::string source_path(const std::string& relative);

// A path in the temporary folder for this test process alone ("pssray_test_<pid>_<name>"):
// ctest -j runs cases in parallel processes, and other checkouts on the machine run their
// own, so fixed names would race. The file is removed when the process ends.
std::string temp_path(const std::string& name);

}  // namespace pss::test
