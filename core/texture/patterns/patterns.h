// The factories of every pattern (one file per pattern family in this folder), registered in
// parser/pattern_registry.cpp.
#pragma once

#include <memory>

#include "core/texture/pattern.h"
#include "core/texture/pattern_args.h"

namespace pss {

std::shared_ptr<const PatternFunction> make_checker(const PatternArgs&);

}  // namespace pss
