// Normals for point clouds: PCA estimation and consistent outward orientation.
#pragma once

#include "core/pointcloud/point_cloud.h"

namespace pss {

// Replaces cloud.normals by unit normals estimated from the `neighbours` nearest points of each
// point (the eigenvector of the smallest eigenvalue of their covariance, PCA), then oriented
// consistently as orient_normals_outward does. Needs neighbours >= 3 and at least 3 points;
// throws PointCloudError otherwise. Runs in parallel (TBB).
void estimate_normals(PointCloud& cloud, int neighbours = 16);

// Keeps the directions of the given normals but flips their signs so that they agree, for
// normals whose signs are unreliable (e.g. written by PCA without orientation).
//
// Method (Hoppe et al. 1992, "Surface reconstruction from unorganized points"): the symmetric
// graph of the `neighbours` nearest points, edges weighted 1 - |n_i . n_j| (plus a small term
// that prefers edges along the tangent plane, so that the walk does not jump across thin
// sheets such as the bunny's ears), a minimum spanning tree by Prim's algorithm, and a walk
// over it flipping each normal to agree with its parent.
//
// Seeding rule, which makes "consistent" mean "outward": every connected component of the
// graph is seeded at its point of largest z, whose normal is made to point to +z. On a closed
// surface the highest point's outward normal is +z. On an open single-view scan whose scanner
// sat on the +z side (as for the Stanford range scans, e.g. bun000.xyz) the highest point is
// seen face-on, so the normals come out facing the scanner.
// Throws PointCloudError when cloud has no normals or neighbours < 1.
void orient_normals_outward(PointCloud& cloud, int neighbours = 16);

}  // namespace pss
