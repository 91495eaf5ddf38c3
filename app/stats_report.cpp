#include "app/stats_report.h"

#include <sys/resource.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/file_output.h"

namespace pss {

long peak_memory_kib() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;  // Linux reports KiB
}

namespace {

// Every projection (also those of balls that gave no hit, and start-surface probes) per hit.
double projections_per_hit(const TraceStats& t) {
  return t.pss_hits ? double(t.pss_projections) / double(t.pss_hits) : 0.0;
}

// The histogram's mean: projections of the balls that converged, per hit.
double converging_projections_per_hit(const TraceStats& t) {
  uint64_t hits = 0, weighted = 0;
  for (int i = 0; i < TraceStats::kProjHistogram; ++i) {
    hits += t.pss_projections_per_hit[size_t(i)];
    weighted += uint64_t(i) * t.pss_projections_per_hit[size_t(i)];
  }
  return hits ? double(weighted) / double(hits) : 0.0;
}

// Passes over the neighbours per fit (every projection and every ball-centre fit).
double plane_passes_per_fit(const TraceStats& t) {
  const uint64_t fits = t.pss_projections + t.pss_cache_misses;
  return fits ? double(t.pss_plane_passes) / double(fits) : 0.0;
}

}  // namespace

std::string stats_summary(const RenderStats& s, const RunTimes& times) {
  const TraceStats& t = s.trace;
  std::ostringstream o;
  const uint64_t rays = t.camera_rays + t.shadow_rays + t.reflected_rays + t.refracted_rays;
  o << "pixels " << s.pixels << " (" << s.supersampled_pixels << " supersampled), threads " << s.threads << "\n"
    << "rays: camera " << t.camera_rays << ", shadow " << t.shadow_rays << ", reflected " << t.reflected_rays
    << ", refracted " << t.refracted_rays << "\n"
    << "shape tests " << t.shape_tests << ", with crossings " << t.shape_hits << "\n";
  if (t.pss_rays > 0) {
    o << "point sets: rays " << t.pss_rays << ", hits " << t.pss_hits << ", projections " << t.pss_projections
      << ", per hit " << projections_per_hit(t) << " (" << converging_projections_per_hit(t)
      << " in the converging balls), cache hits " << t.pss_cache_hits << ", misses "
      << t.pss_cache_misses << ", non-converged " << t.pss_non_converged << ", plane passes per fit "
      << plane_passes_per_fit(t) << "\n";
    o << "projections per hit histogram:";
    for (int i = 0; i < TraceStats::kProjHistogram; ++i)
      o << " " << i << (i + 1 == TraceStats::kProjHistogram ? "+" : "") << ":" << t.pss_projections_per_hit[size_t(i)];
    o << "\n";
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "time: parse %.3f s (shape setup %.3f s), prepare %.3f s, render %.3f s (%.2f Mrays/s), write %.3f s; peak memory %.1f MiB\n",
                times.parse_seconds, times.shape_setup_seconds, s.seconds_prepare, s.seconds_render,
                s.seconds_render > 0 ? double(rays) / s.seconds_render / 1e6 : 0.0, times.write_seconds,
                double(peak_memory_kib()) / 1024.0);
  o << buf;
  return o.str();
}

void write_stats_json(const std::string& path, const RenderStats& s, const RunTimes& times) {
  const TraceStats& t = s.trace;
  nlohmann::json j;
  j["pixels"] = s.pixels;
  j["supersampled_pixels"] = s.supersampled_pixels;
  j["threads"] = s.threads;
  j["rays"] = {{"camera", t.camera_rays}, {"shadow", t.shadow_rays}, {"reflected", t.reflected_rays},
               {"refracted", t.refracted_rays}};
  j["intersections"] = {{"shape_tests", t.shape_tests}, {"shape_hits", t.shape_hits},
                        {"bvh_node_visits", t.bvh_node_visits}};
  j["point_sets"] = {{"rays", t.pss_rays},
                     {"balls_crossed", t.pss_balls_crossed},
                     {"balls_tried", t.pss_balls_tried},
                     {"hits", t.pss_hits},
                     {"projections", t.pss_projections},
                     {"projections_per_hit_mean", projections_per_hit(t)},
                     {"projections_per_hit_converging_mean", converging_projections_per_hit(t)},
                     {"projections_per_hit_histogram", t.pss_projections_per_hit},
                     {"cache_hits", t.pss_cache_hits},
                     {"cache_misses", t.pss_cache_misses},
                     {"non_converged", t.pss_non_converged},
                     {"plane_passes", t.pss_plane_passes},
                     {"plane_passes_per_fit", plane_passes_per_fit(t)}};
  j["seconds"] = {{"parse", times.parse_seconds}, {"shape_setup", times.shape_setup_seconds}, {"prepare", s.seconds_prepare}, {"render", s.seconds_render},
                  {"write", times.write_seconds}};
  j["peak_memory_bytes"] = peak_memory_kib() * 1024L;
  write_file_whole(path, j.dump(2) + "\n");
}

}  // namespace pss
