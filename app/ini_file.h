// POV-Ray .ini files (`pssray scene.ini`, `pssray res.ini[Low]`, `+Iscene.ini`): their
// options as the POV-Ray switches they stand for, which translate_povray_args then reads.
#pragma once

#include <string>
#include <vector>

namespace pss {

// True for an argument naming an ini file: `name.ini` or `name.ini[Section]`.
bool is_ini_argument(const std::string& arg);

// The options of the ini file `arg` names (its unlabeled part, or the section given in
// brackets), as POV-Ray switches (+I... +W... Declare=N=V). A relative Input_File_Name is
// taken from the ini file's folder, so the ini works from any folder. Nested ini files are
// expanded (10 deep at most). Throws std::invalid_argument "file:line: message".
std::vector<std::string> ini_arguments(const std::string& arg, int depth = 0);

}  // namespace pss
