// POV-Ray's animation options (+KFI +KFF +KI +KF +SF +EF +KC +K) and the frames they make:
// each frame's clock values and its numbered output file, as POV-Ray 3.7 gives them (measured).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "parser/load_scene.h"

namespace pss {

struct AnimationOptions {
  int initial_frame = 1, final_frame = 1;  // POV-Ray's defaults: a still
  double initial_clock = 0, final_clock = 1;
  std::optional<int> subset_start, subset_end;
  bool cyclic = false;
  std::optional<double> clock;  // +K: a still's clock
};

struct Frame {
  ParseOptions::Animation values;  // what clock, frame_number, ... read
  std::string output;              // the image file
};

// The frames to render, in order. An animation is final_frame > initial_frame; otherwise one
// still frame (clock_on and the clock set only by +K). Throws std::invalid_argument on
// options that make no frames.
std::vector<Frame> animation_frames(const AnimationOptions& a, const std::string& output);

// `out.png` for frame 7 of 1..10: `out07.png` (as many digits as the final frame has).
std::string frame_output_name(const std::string& output, int frame, int final_frame);

}  // namespace pss
