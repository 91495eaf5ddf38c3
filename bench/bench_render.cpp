// Scene-level benchmark: render time against the number of objects, to show the bounding
// hierarchy at work. Usage: bench_render [width height]. Prints one line per scene size.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/render.h"
#include "parser/load_scene.h"

namespace {

std::string grid_scene(int n) {
  std::ostringstream s;
  s << "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
       "camera { location <0, 12, -30> look_at <0, 0, 0> angle 50 }\n"
       "light_source { <20, 40, -30> color rgb 1 }\n"
       "plane { y, -1 pigment { checker color rgb 1 color rgb 0.3 } }\n";
  const int side = 1 + static_cast<int>(std::sqrt(double(n)));
  for (int i = 0; i < n; ++i) {
    const double x = (i % side) - side / 2.0, z = (i / side) - side / 2.0;
    s << "sphere { <" << x * 20.0 / side << ", 0, " << z * 20.0 / side << ">, " << 8.0 / side
      << " pigment { rgb <0.8, 0.5, 0.3> } finish { phong 0.5 reflection 0.2 } }\n";
  }
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  const int w = argc > 2 ? std::atoi(argv[1]) : 320, h = argc > 2 ? std::atoi(argv[2]) : 240;
  std::printf("%8s %10s %10s %12s %14s\n", "objects", "prepare_s", "render_s", "Mrays/s", "shape_tests/px");
  for (int n : {1, 10, 100, 1000, 10000}) {
    const pss::Scene scene = pss::load_scene_string(grid_scene(n), "bench.pss");
    pss::RenderOptions opt;
    opt.width = w;
    opt.height = h;
    pss::RenderStats stats;
    pss::render(scene, opt, stats);
    const auto& t = stats.trace;
    const double rays = double(t.camera_rays + t.shadow_rays + t.reflected_rays + t.refracted_rays);
    std::printf("%8d %10.4f %10.4f %12.3f %14.2f\n", n, stats.seconds_prepare, stats.seconds_render,
                rays / stats.seconds_render / 1e6, double(t.shape_tests) / double(stats.pixels));
  }
  return 0;
}
