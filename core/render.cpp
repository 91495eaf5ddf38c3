#include "core/render.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <unistd.h>

#include "core/cameras/focal_blur.h"
#include "core/cameras/mesh_camera.h"
#include "core/integrator.h"
#include "core/parallel.h"
#include "core/scene_bvh.h"

namespace pss {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Deterministic jitter in [-0.5, 0.5) from the sample's integer coordinates, so the image
// does not depend on thread count or scheduling (POV-Ray 3.7 also hashes the position).
double hash_jitter(uint32_t x, uint32_t y, uint32_t s) {
  uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ s * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return double(h) / 4294967296.0 - 0.5;
}

struct Tile {
  int x0, y0, x1, y1;
};

class ProgressLine {
 public:
  ProgressLine(bool enabled, uint64_t total) : enabled_(enabled), total_(total), start_(Clock::now()) {}
  void advance(uint64_t units, uint64_t rays) {
    const uint64_t done = done_.fetch_add(units) + units;
    rays_.fetch_add(rays);
    if (!enabled_) return;
    const double now = seconds_since(start_);
    double last = last_print_.load();
    if (now - last < 0.25 && done < total_) return;
    if (!last_print_.compare_exchange_strong(last, now)) return;  // another thread prints
    const double frac = double(done) / double(total_);
    const double left = frac > 0 ? now * (1 - frac) / frac : 0;
    std::fprintf(stderr, "\r%5.1f%% | %.2f Mrays/s | %.1f s elapsed, %.1f s left   ", 100 * frac,
                 double(rays_.load()) / std::max(now, 1e-9) / 1e6, now, left);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  uint64_t total_;
  Clock::time_point start_;
  std::atomic<uint64_t> done_{0}, rays_{0};
  std::atomic<double> last_print_{-1.0};
};

std::vector<Tile> make_tiles(int w, int h, int tile_size) {
  std::vector<Tile> tiles;
  const int ts = std::max(1, tile_size);
  for (int y = 0; y < h; y += ts)
    for (int x = 0; x < w; x += ts) tiles.push_back({x, y, std::min(x + ts, w), std::min(y + ts, h)});
  return tiles;
}

// POV-Ray's method 1 decision. A pixel differing from its left or top neighbour by at least
// the threshold (sum of |delta| over r, g, b on colours encoded with gamma 2.5; POV-Ray adds
// the transmit channel, which is 0 without alpha output) is supersampled, and so is that
// neighbour. Unlike POV-Ray, the comparison uses the whole image rather than 32x32 blocks,
// so the result does not depend on the tile size or thread count.
std::vector<char> pixels_to_supersample(const Image& img, double threshold) {
  auto encoded = [&](size_t i, int c) { return std::pow(std::clamp(img.color[i][c], 0.0, 1.0), 1.0 / 2.5); };
  auto differs = [&](size_t a, size_t b) {
    double sum = 0;
    for (int c = 0; c < 3; ++c) sum += std::abs(encoded(a, c) - encoded(b, c));
    return sum >= threshold;
  };
  std::vector<char> marked(size_t(img.width) * size_t(img.height), 0);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const size_t i = img.index(x, y);
      if (x > 0 && differs(i, img.index(x - 1, y))) marked[i] = marked[img.index(x - 1, y)] = 1;
      if (y > 0 && differs(i, img.index(x, y - 1))) marked[i] = marked[img.index(x, y - 1)] = 1;
    }
  return marked;
}

// One render's passes over its tiles, on its own threads (core/parallel.h), with one
// RenderContext per thread. Every pass stops early when the render is cancelled.
class TilePasses {
 public:
  TilePasses(const Scene& scene, const Integrator& integrator, const RenderOptions& opt, Image& img, int threads)
      : scene_(scene),
        integrator_(integrator),
        opt_(opt),
        img_(img),
        tiles_(make_tiles(img.width, img.height, opt.tile_size)),
        loop_(threads),
        // Progress counts pixels of work: one pass without AA, plus the supersampling pass.
        progress_(opt.progress, uint64_t(img.width) * uint64_t(img.height) * (opt.aa_threshold >= 0 ? 2 : 1)) {}

  // Pass 1: one ray through each pixel centre. Returns the pixels rendered.
  uint64_t centres() {
    return for_each_row([&](int y, int x0, int x1, RenderContext& ctx) -> uint64_t {
             for (int x = x0; x < x1; ++x) {
               const TraceResult r = sample(x + 0.5, y + 0.5, ctx);
               const size_t i = img_.index(x, y);
               img_.color[i] = r.color;
               if (opt_.want_depth) img_.depth[i] = float(r.depth);
               if (opt_.want_normal) img_.normal[i] = r.normal;
             }
             return 0;
           })
        .pixels;
  }

  // Pass 3: an R x R grid of jittered samples in each marked pixel, averaged with the centre
  // sample. Returns how many pixels it supersampled.
  uint64_t supersample(const std::vector<char>& marked) {
    const int r = std::max(1, opt_.aa_depth);
    return for_each_row([&](int y, int x0, int x1, RenderContext& ctx) -> uint64_t {
             uint64_t count = 0;
             for (int x = x0; x < x1; ++x) {
               const size_t i = img_.index(x, y);
               if (!marked[i]) continue;
               ++count;
               RGB sum = img_.color[i];
               for (int sy = 0; sy < r; ++sy)
                 for (int sx = 0; sx < r; ++sx) {
                   const uint32_t s = uint32_t(sy * r + sx);
                   const double jx = hash_jitter(uint32_t(x), uint32_t(y), 2 * s) / r;
                   const double jy = hash_jitter(uint32_t(x), uint32_t(y), 2 * s + 1) / r;
                   sum += sample(x + (sx + 0.5) / r + jx, y + (sy + 0.5) / r + jy, ctx).color;
                 }
               img_.color[i] = sum / double(r * r + 1);
             }
             return count;
           })
        .counted;
  }

  bool stopped() const { return stopped_.load(); }

  void finish(TraceStats& total) {
    progress_.finish();
    loop_.for_each_context([&](const RenderContext& ctx) { total.add(ctx.stats); });
  }

 private:
  TraceResult sample(double px, double py, RenderContext& ctx) const {
    const double x0 = px / img_.width - 0.5, y0 = 0.5 - py / img_.height;
    const Camera& cam = scene_.camera;
    if (cam.mesh) return mesh_sample(*cam.mesh, px, py, ctx);
    if (cam.focal_blur()) return blurred_sample(px, py, x0, y0, ctx);
    Ray ray;
    if (!cam.make_ray(x0, y0, ray)) return {};  // outside the projection: black, as POV-Ray
    if (cam.normal) perturb_camera_ray(ray, x0, y0, ctx);
    return integrator_.trace_camera_ray(ray, ctx);
  }

  // POV-Ray perturbs a camera ray's direction by the camera normal's pattern at <x0, y0, 0>.
  void perturb_camera_ray(Ray& ray, double x0, double y0, RenderContext& ctx) const {
    PatternPoint at;
    at.p = Vec3(x0, y0, 0);
    ray.dir = scene_.camera.normal->perturb(ray.dir, at, ctx).normalized();
  }

  TraceResult blurred_sample(double px, double py, double x0, double y0, RenderContext& ctx) const;
  TraceResult mesh_sample(const MeshCamera& mc, double px, double py, RenderContext& ctx) const;

  // Cancellation is polled once per tile row: a row is short enough to stop within a
  // fraction of a second, and a relaxed load per row costs nothing.
  bool cancelled() {
    if (!opt_.cancel || !opt_.cancel->load(std::memory_order_relaxed)) return false;
    stopped_.store(true, std::memory_order_relaxed);
    return true;
  }

  struct Totals {
    uint64_t pixels = 0;   // in the rows done
    uint64_t counted = 0;  // the rows' results summed
  };
  // Runs row(y, x0, x1, this thread's context) -> count over the rows of every tile, in
  // parallel, until cancelled, and reports progress.
  template <class Row>
  Totals for_each_row(Row&& row) {
    std::atomic<uint64_t> pixels{0}, counted{0};
    loop_.run(tiles_.size(), [&](size_t ti, RenderContext& ctx) {
      const Tile& t = tiles_[ti];
      const uint64_t rays_before = ctx.stats.camera_rays;
      uint64_t done = 0, count = 0;
      for (int y = t.y0; y < t.y1 && !cancelled(); ++y, done += uint64_t(t.x1 - t.x0))
        count += row(y, t.x0, t.x1, ctx);
      pixels += done;
      counted += count;
      progress_.advance(done, ctx.stats.camera_rays - rays_before);
    });
    return {pixels.load(), counted.load()};
  }

  const Scene& scene_;
  const Integrator& integrator_;
  const RenderOptions& opt_;
  Image& img_;
  const std::vector<Tile> tiles_;
  PerThreadLoop<RenderContext> loop_;
  ProgressLine progress_;
  std::atomic<bool> stopped_{false};
};

// Focal blur: batches of lens samples until POV-Ray's confidence test passes (the variance of
// the mean below the threshold in every channel) or blur_samples are taken.
TraceResult TilePasses::blurred_sample(double px, double py, double x0, double y0, RenderContext& ctx) const {
  const Camera& cam = scene_.camera;
  const int most = cam.blur_samples;
  const int least = std::min(most, cam.blur_samples_min > 0 ? cam.blur_samples_min : most < 7 ? 4 : 7);
  // Sub-pixel positions of 1/16 pixel tell supersamples apart (integers: exact in double).
  const auto hx = uint32_t(int64_t(std::floor(px * 16))), hy = uint32_t(int64_t(std::floor(py * 16)));
  TraceResult first;
  RGB sum = RGB::Zero(), sum_sq = RGB::Zero();
  int n = 0;
  while (n < most) {
    const LensSample s = lens_sample(hx, hy, n, most);
    Ray ray;
    RGB c = RGB::Zero();
    if (cam.make_ray(x0 + s.dx / img_.width, y0 - s.dy / img_.height, ray)) {
      if (cam.normal) perturb_camera_ray(ray, x0, y0, ctx);
      const TraceResult r = integrator_.trace_camera_ray(through_lens(cam, ray, s.u, s.v), ctx);
      if (n == 0) first = r;
      c = r.color.min(1.0).max(0.0);  // POV-Ray clips each sample before averaging
    }
    sum += c;
    sum_sq += c * c;
    ++n;
    if (n < least || n % 4 != 0) continue;
    const RGB mean = sum / n;
    const RGB var_of_mean = (sum_sq / n - mean * mean) / n;
    if ((var_of_mean < blur_threshold(cam, n)).all()) break;
  }
  first.color = sum / n;
  return first;
}

// mesh_camera: the mean of the pixel's rays that have a face (POV-Ray leaves the others out of
// the mean); black when none has. A camera normal is taken at <0, 0, 0>, where POV-Ray's mesh
// camera leaves its image position.
TraceResult TilePasses::mesh_sample(const MeshCamera& mc, double px, double py, RenderContext& ctx) const {
  const Camera& cam = scene_.camera;
  TraceResult first;
  RGB sum = RGB::Zero();
  int n = 0;
  for (int k = 0; k < mc.rays_per_pixel(); ++k) {
    Ray ray;
    if (!mc.make_ray(cam, px, py, img_.width, img_.height, k, ray)) continue;
    if (cam.normal) perturb_camera_ray(ray, 0, 0, ctx);
    const TraceResult r = integrator_.trace_camera_ray(ray, ctx, mc.max_distance());
    if (n == 0) first = r;
    sum += r.color;
    ++n;
  }
  if (n > 0) first.color = sum / n;
  return first;
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& opt, RenderStats& stats) {
  const auto t_prepare = Clock::now();
  const SceneBvh bvh(scene.objects);
  const Integrator integrator(scene, bvh);
  stats.seconds_prepare = seconds_since(t_prepare);

  const int w = opt.width, h = opt.height;
  Image img(w, h);
  if (opt.want_depth) img.depth.assign(size_t(w) * size_t(h), std::numeric_limits<float>::infinity());
  if (opt.want_normal) img.normal.assign(size_t(w) * size_t(h), Vec3::Zero());
  const int threads = opt.threads > 0 ? opt.threads : default_concurrency();
  stats.threads = threads;

  const auto t_render = Clock::now();
  TilePasses passes(scene, integrator, opt, img, threads);
  stats.pixels = uint64_t(w) * uint64_t(h);
  stats.pixels_done = passes.centres();
  if (opt.aa_threshold >= 0 && !passes.stopped())
    stats.supersampled_pixels = passes.supersample(pixels_to_supersample(img, opt.aa_threshold));
  stats.completed = !passes.stopped();
  passes.finish(stats.trace);
  stats.seconds_render = seconds_since(t_render);
  return img;
}

}  // namespace pss
