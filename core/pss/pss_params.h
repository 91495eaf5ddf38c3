// Parameters of a point set surface, in the point cloud's own units.
#pragma once

namespace pss {

enum class ProjectionKind { mls, apss };

// Weight of a neighbour at distance d from the weight centre.
//  gaussian: the paper's exp(-d^2/h^2), cut off at c = cutoff*h, minus the tangent line of
//            exp(-u) at the cutoff (u = d^2/h^2): exp(-u) - exp(-c^2) (1 + c^2 - u), which
//            reaches 0 with zero slope at the cutoff. DEVIATION from the paper (a hard cutoff):
//            the hard cutoff's jump of exp(-9) = 1.2e-4 of the centre weight moves rho by
//            ~1e-5 h whenever a neighbour crosses the cutoff, ten times the default epsilon
//            (1e-6 h), so iterations near such a jump 2-cycle without ever reaching epsilon
//            (bunny, 640x480: 819 stalled balls and 50 pinholes with the hard cutoff, 243 and 0
//            with the taper). The change to each weight is below 1.2e-3 of the centre weight.
//  wendland: (1 - d^2/R^2)^4 with R = wendland_radius*h: compact, no exp, no jump.
enum class WeightKind { gaussian, wendland };

struct PssParams {
  double h = 0;                    // feature size (the Gaussian's width); 0: the default rule
  // A single range scan is an open sheet, not the boundary of a solid: a ray that enters it
  // may never leave through it. Such a surface keeps its last entry (its inside is "behind
  // the scan", like POV-Ray's disc), and missing crossings are not searched for.
  bool open_surface = false;
  double ball_radius = 0.75;       // Br as a fraction of h, in (0.5, 1]
  double epsilon = 0;              // absolute convergence distance (0: precision * h)
  double precision = 1e-6;         // convergence distance in units of h, when epsilon is 0
  ProjectionKind projection = ProjectionKind::mls;
  WeightKind weight = WeightKind::gaussian;
  double cutoff = 3.0;             // Gaussian cutoff in units of h
  double wendland_radius = 2.5;    // Wendland support in units of h
  int max_iterations = 10;         // projections per ball before giving up on it (twice
                                   // that once the iterates bracket a sign change)
  int max_plane_iterations = 16;   // weighted-plane fixed-point iterations per projection
  // MLS only, DEVIATION from the paper: after the first plane iteration a neighbour whose
  // normal makes a cosine c with the current plane normal is weighted by
  // smoothstep((c - (agreement - 0.25)) / 0.5): full weight within 60 degrees, none beyond 90.
  // Thin parts (the bunny's ears) put both sheets in one support; without this the fitted
  // plane jumps between them and rho is discontinuous there, so no point of the ray is within
  // epsilon of its projection (pinholes at the ear rims). Smooth surfaces sampled at
  // h = 2.5 x spacing keep all neighbours within 60 degrees, where nothing changes.
  // A value <= -1.25 turns it off.
  double normal_agreement = 0.25;

  double eps() const { return epsilon > 0 ? epsilon : precision * h; }
  double support() const { return (weight == WeightKind::gaussian ? cutoff : wendland_radius) * h; }
  double ball() const { return ball_radius * h; }
};

}  // namespace pss
