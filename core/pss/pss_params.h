// Parameters of a point set surface, in the point cloud's own units.
#pragma once

namespace pss {

enum class ProjectionKind { mls, apss };

// Weight of a neighbour at distance d from the weight centre.
//  gaussian: exp(-d^2/h^2), truncated at cutoff*h (the paper's weight; the truncation
//            jump is exp(-cutoff^2): 1.2e-4 at the default cutoff 3).
//  wendland: (1 - d^2/R^2)^4 with R = wendland_radius*h: compact, no exp, no jump.
enum class WeightKind { gaussian, wendland };

struct PssParams {
  double h = 0;                    // feature size (the Gaussian's width); 0: the default rule
  double ball_radius = 0.75;       // Br as a fraction of h, in (0.5, 1]
  double epsilon = 0;              // absolute convergence distance (0: precision * h)
  double precision = 1e-6;         // convergence distance in units of h, when epsilon is 0
  ProjectionKind projection = ProjectionKind::mls;
  WeightKind weight = WeightKind::gaussian;
  double cutoff = 3.0;             // Gaussian cutoff in units of h
  double wendland_radius = 2.5;    // Wendland support in units of h
  int max_iterations = 10;         // projections per ball before giving up on it
  double stall_accept = 1e-3;      // a stalled ball's best point is kept below this * h
  int max_plane_iterations = 16;   // weighted-plane fixed-point iterations per projection

  double eps() const { return epsilon > 0 ? epsilon : precision * h; }
  double support() const { return (weight == WeightKind::gaussian ? cutoff : wendland_radius) * h; }
  double ball() const { return ball_radius * h; }
};

}  // namespace pss
