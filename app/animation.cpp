#include "app/animation.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace pss {

std::string frame_output_name(const std::string& output, int frame, int final_frame) {
  const int digits = static_cast<int>(std::to_string(std::max(final_frame, 0)).size());
  char number[32];
  std::snprintf(number, sizeof number, "%0*d", digits, frame);
  const std::filesystem::path p(output);
  std::filesystem::path named = p.parent_path() / (p.stem().string() + number);
  named += p.extension();
  return named.string();
}

// POV-Ray 3.7 (measured): clock_delta = (final_clock - initial_clock) / (final_frame -
// initial_frame), and a cyclic animation counts one frame more (final_frame reads one more
// and the last frame stops short of final_clock); frames outside the subset are skipped but
// keep their clock values.
std::vector<Frame> animation_frames(const AnimationOptions& a, const std::string& output) {
  if (a.final_frame < a.initial_frame)
    throw std::invalid_argument("final frame " + std::to_string(a.final_frame) + " is before initial frame " +
                                std::to_string(a.initial_frame));
  if (a.final_frame == a.initial_frame) {  // a still; +K gives it a clock (and clock_on)
    Frame still;
    still.values.clock = a.clock.value_or(0);
    still.values.clock_on = a.clock.has_value();
    still.output = output;
    return {still};
  }
  const int last = a.final_frame + (a.cyclic ? 1 : 0);
  const double delta = (a.final_clock - a.initial_clock) / (last - a.initial_frame);
  const int from = std::max(a.initial_frame, a.subset_start.value_or(a.initial_frame));
  const int to = std::min(a.final_frame, a.subset_end.value_or(a.final_frame));
  if (from > to)
    throw std::invalid_argument("the subset of frames " + std::to_string(from) + " to " + std::to_string(to) +
                                " is empty");
  std::vector<Frame> frames;
  for (int n = from; n <= to; ++n) {
    Frame f;
    f.values.clock_on = true;
    f.values.frame_number = n;
    f.values.initial_frame = a.initial_frame;
    f.values.final_frame = last;
    f.values.initial_clock = a.initial_clock;
    f.values.final_clock = a.final_clock;
    f.values.clock_delta = delta;
    f.values.clock = a.initial_clock + (n - a.initial_frame) * delta;
    f.output = frame_output_name(output, n, a.final_frame);
    frames.push_back(f);
  }
  return frames;
}

}  // namespace pss
