// The end-of-render statistics: a human summary on stderr and the same figures as JSON.
#pragma once

#include <string>

#include "core/render.h"

namespace pss {

struct RunTimes {
  double parse_seconds = 0;
  double shape_setup_seconds = 0;  // part of parse_seconds
  double write_seconds = 0;
};

std::string stats_summary(const RenderStats& stats, const RunTimes& times);
// Whole or not at all (write_file_whole); throws std::runtime_error naming the file.
void write_stats_json(const std::string& path, const RenderStats& stats, const RunTimes& times);
long peak_memory_kib();

}  // namespace pss
