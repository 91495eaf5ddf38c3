// A render-ready scene: what the parser's evaluator builds and the integrator reads.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/atmosphere/fog.h"
#include "core/atmosphere/rainbow.h"
#include "core/atmosphere/sky_sphere.h"
#include "core/camera.h"
#include "core/light.h"
#include "core/object.h"

namespace pss {

struct GlobalSettings {
  int max_trace_level = 5;
  double adc_bailout = 1.0 / 255.0;
  RGB ambient_light = RGB::Ones();
  // Output encoding: POV-Ray 3.7 with assumed_gamma 1 writes sRGB; a legacy scene (no
  // #version, language 3.62) writes linear values unencoded (gamma correction off).
  bool legacy_gamma = false;   // true: write values un-encoded
  double assumed_gamma = 1.0;  // 3.7 scenes: display gamma = sRGB; assumed_gamma 2.2 writes raw
  double language_version = 3.62;
  // irid's wavelengths for red, green and blue (POV-Ray's default, r3_4 3.4.1.5; measured).
  RGB irid_wavelength = RGB(0.70, 0.52, 0.48);
};

struct Scene {
  Camera camera;
  std::vector<Light> lights;  // the global lights (not those of a light_group)
  std::vector<std::unique_ptr<LightGroup>> light_groups;  // what Primitive::light_group points at
  Color background;  // black unless a background statement says otherwise
  std::shared_ptr<const SkySphere> sky;  // null: none (rays that miss see the background)
  std::vector<Fog> fogs;
  std::vector<Rainbow> rainbows;
  GlobalSettings globals;
  std::vector<std::unique_ptr<Object>> objects;  // top-level objects
  std::vector<std::string> warnings;             // parse warnings, already formatted
  // Time spent in shape factories while building (point sets: loading, normals, kd-tree,
  // ball hierarchy), part of the parse time.
  double seconds_shape_setup = 0;
  // Every distinct shape, for what it learnt while rendering (Shape::render_notes).
  std::vector<std::shared_ptr<const Shape>> shapes;
};

// The shapes' render notes, in the order the scene built them.
inline std::vector<std::string> render_notes(const Scene& scene) {
  std::vector<std::string> notes;
  for (const auto& s : scene.shapes) s->render_notes(notes);
  return notes;
}

}  // namespace pss
