// mesh_camera (rays from mesh faces, the four distribution types) and a light's
// projected_through: what the parser makes of them, the rays of known pixels
// (analytic), and the errors (exact messages).
#include <cmath>

#include "core/cameras/mesh_camera.h"
#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

namespace {

// Two faces whose normal, (p3 - p1) x (p2 - p1), is -z: centroids (1/3, 1/3, 0) and
// (7/3, 1/3, 0); and a third at (13/3, 1/3, 0).
const char* const kTwoFaces =
    "#declare M = mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } triangle { <2, 0, 0>, <3, 0, 0>, <2, 1, 0> } }\n";
const char* const kThreeFaces =
    "#declare M3 = mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } triangle { <2, 0, 0>, <3, 0, 0>, <2, 1, 0> } "
    "triangle { <4, 0, 0>, <5, 0, 0>, <4, 1, 0> } }\n";

const MeshCamera& mesh_camera(const Scene& s) {
  REQUIRE(s.camera.mesh);
  return *s.camera.mesh;
}

}  // namespace

TEST_CASE("mesh_camera: distribution 0, offset along the normal, then the mesh's transform") {
  const Scene s = load37(std::string(kTwoFaces) +
                         "camera { mesh_camera { 1 0 mesh { M scale <1, 1, 2> translate 5*z } } location <0, 0, 0.5> }");
  const MeshCamera& mc = mesh_camera(s);
  CHECK(mc.rays_per_pixel() == 1);
  CHECK(mc.distribution() == MeshCamera::Distribution::PerRay);
  CHECK(mc.max_distance() == kInfinity);
  Ray r;
  // Pixel (0, 0) of a 2 x 1 image: face 0, its start 0.5 along the normal before the scaling.
  REQUIRE(mc.make_ray(s.camera, 0.5, 0.5, 2, 1, 0, r));
  CHECK(r.origin.isApprox(Vec3(1.0 / 3, 1.0 / 3, 5 - 1), 1e-6));
  CHECK(r.dir.isApprox(Vec3(0, 0, -1)));
  REQUIRE(mc.make_ray(s.camera, 1.9, 0.2, 2, 1, 0, r));  // any point of pixel 1: face 1
  CHECK(r.origin.isApprox(Vec3(7.0 / 3, 1.0 / 3, 4), 1e-6));
  // POV-Ray 3.7.0 indexes row j > 0 by face row j - 1: row 1 of 2 x 3 takes face 0, row 2 face
  // 2, which the mesh does not have.
  REQUIRE(mc.make_ray(s.camera, 1.5, 1.5, 2, 3, 0, r));
  CHECK(r.origin.isApprox(Vec3(7.0 / 3, 1.0 / 3, 4), 1e-6));
  CHECK(!mc.make_ray(s.camera, 0.5, 2.5, 2, 3, 0, r));
  // direction.z < 0 reverses the rays.
  const Scene back = load37(std::string(kTwoFaces) + "camera { mesh_camera { 1 0 mesh { M } } direction -z }");
  REQUIRE(mesh_camera(back).make_ray(back.camera, 0.5, 0.5, 2, 1, 0, r));
  CHECK(r.dir.isApprox(Vec3(0, 0, 1)));
}

TEST_CASE("mesh_camera: several rays per pixel, summed meshes, side by side") {
  Ray r;
  // Distribution 0: ray k takes mesh k.
  const Scene per_ray = load37(std::string(kTwoFaces) + "camera { mesh_camera { 2 0 7.5 mesh { M } mesh { M translate y } } }");
  const MeshCamera& a = mesh_camera(per_ray);
  CHECK(a.max_distance() == 7.5);
  REQUIRE(a.make_ray(per_ray.camera, 0.5, 0.5, 2, 1, 1, r));
  CHECK(r.origin.isApprox(Vec3(1.0 / 3, 4.0 / 3, 0), 1e-6));
  // Distribution 1: the faces of all meshes in one list; POV-Ray 3.7 gives the second ray of a
  // pixel the face one whole list further on, so it never has one.
  const Scene summed = load37(std::string(kTwoFaces) + "camera { mesh_camera { 2 1 mesh { M } mesh { M translate y } } }");
  const MeshCamera& b = mesh_camera(summed);
  REQUIRE(b.make_ray(summed.camera, 0.5, 2.5, 2, 3, 0, r));  // face 2: the second mesh's face 0
  CHECK(r.origin.isApprox(Vec3(1.0 / 3, 4.0 / 3, 0), 1e-6));
  CHECK(!b.make_ray(summed.camera, 0.5, 0.5, 2, 2, 1, r));
  // Distribution 2: columns 0-1 of a 4-wide image take mesh 0, columns 2-3 mesh 1, whose faces
  // POV-Ray indexes by y * 2 + x: column 2 of row 0 is its face 2.
  const Scene side = load37(std::string(kThreeFaces) + "camera { mesh_camera { 1 2 mesh { M3 } mesh { M3 translate y } } }");
  const MeshCamera& c = mesh_camera(side);
  REQUIRE(c.make_ray(side.camera, 1.5, 0.5, 4, 1, 0, r));
  CHECK(r.origin.isApprox(Vec3(7.0 / 3, 1.0 / 3, 0), 1e-6));
  REQUIRE(c.make_ray(side.camera, 2.5, 0.5, 4, 1, 0, r));
  CHECK(r.origin.isApprox(Vec3(13.0 / 3, 4.0 / 3, 0), 1e-6));
  CHECK(!c.make_ray(side.camera, 3.5, 0.5, 4, 1, 0, r));  // face 3 of mesh 1: none
}

TEST_CASE("mesh_camera: distribution 3 maps pixels through uv, smooth interpolates normals") {
  const std::string tri =
      "#declare U = mesh2 { vertex_vectors { 3, <0, 0, 0>, <4, 0, 0>, <0, 4, 0> } "
      "normal_vectors { 3, <0, 0, -1>, <1, 0, -1>, <0, 1, -1> } "
      "uv_vectors { 3, <0, 0>, <1, 0>, <0, 1> } face_indices { 1, <0, 1, 2> } }\n";
  Ray r;
  const Scene flat = load37(tri + "camera { mesh_camera { 1 3 mesh { U } } }");
  // Pixel (1, 2) of a 4 x 4 image: POV-Ray 3.7.0 reads uv at its corner, (1/4, 1 - 2/4): the
  // point of weights 1/4, 1/4, 1/2.
  REQUIRE(mesh_camera(flat).make_ray(flat.camera, 1.5, 2.5, 4, 4, 0, r));
  CHECK(r.origin.isApprox(Vec3(1, 2, 0)));
  CHECK(r.dir.isApprox(Vec3(0, 0, -1)));
  CHECK(!mesh_camera(flat).make_ray(flat.camera, 3.5, 0.5, 4, 4, 0, r));  // u + v > 1: no face
  const Scene smooth = load37(tri + "camera { mesh_camera { 1 3 mesh { U } smooth } }");
  REQUIRE(mesh_camera(smooth).make_ray(smooth.camera, 1.5, 2.5, 4, 4, 0, r));
  const Vec3 n = 0.25 * Vec3(0, 0, -1) + 0.25 * Vec3(1, 0, -1).normalized() + 0.5 * Vec3(0, 1, -1).normalized();
  CHECK(r.dir.isApprox(n.normalized(), 1e-6));
}

TEST_CASE("mesh_camera: errors") {
  const std::string m = kTwoFaces;
  CHECK(error_line37(m + "camera { mesh_camera { 0 0 mesh { M } } }") ==
        "scene.pss:4:24: error: mesh_camera: rays per pixel must be a whole number from 1 to 4096, found 0");
  CHECK(error_line37(m + "camera { mesh_camera { 1e9 0 mesh { M } } }") ==
        "scene.pss:4:24: error: mesh_camera: rays per pixel must be a whole number from 1 to 4096, found 1e+09");
  CHECK(error_line37(m + "camera { mesh_camera { 1 4 mesh { M } } }") ==
        "scene.pss:4:26: error: mesh_camera: the distribution type must be a whole number from 0 to 3, found 4");
  CHECK(error_line37(m + "camera { mesh_camera { 1 } }") ==
        "scene.pss:4:24: error: mesh_camera needs its rays per pixel and its distribution type (0 to 3) first");
  CHECK(error_line37(m + "camera { mesh_camera { 1 0 } }") ==
        "scene.pss:4:10: error: mesh_camera needs a mesh or mesh2 after its numbers");
  CHECK(error_line37(m + "camera { mesh_camera { 2 0 mesh { M } } }") ==
        "scene.pss:4:24: error: mesh_camera: distribution type 0 gives ray k of a pixel to mesh k, so 2 rays per "
        "pixel need 2 meshes, found 1");
  CHECK(error_line37(m + "camera { mesh_camera { 2 2 mesh { M } mesh { M } } }") ==
        "scene.pss:4:24: error: mesh_camera: distribution type 2 takes 1 ray per pixel, found 2");
  CHECK(error_line37(m + "camera { mesh_camera { 1 0 mesh { M } smooth } }") ==
        "scene.pss:4:10: error: mesh_camera: 'smooth' works only with distribution type 3, found 0");
  CHECK(error_line37(m + "camera { mesh_camera { 1 3 mesh { M } } }") ==
        "scene.pss:4:28: error: mesh_camera: distribution type 3 maps pixels through the mesh's uv coordinates, "
        "and face 0 has none (give uv_vectors)");
  CHECK(error_line37(m + "camera { mesh_camera { 1 0 sphere { 0, 1 } } }") ==
        "scene.pss:4:28: error: mesh_camera takes only mesh and mesh2 objects, found 'sphere'");
  CHECK(error_line37(m + "camera { mesh_camera { 1 0 mesh { M } 3 } }") ==
        "scene.pss:4:39: error: mesh_camera: its numbers come before its meshes");
  CHECK(error_line37(m + "camera { mesh_camera { 1 0 mesh { M } } angle 60 }") ==
        "scene.pss:4:47: error: a mesh_camera takes no 'angle' (its meshes give the view)");
  CHECK(error_line37(m + "camera { mesh_camera { 1 0 mesh { M } } aperture 1 blur_samples 4 }") ==
        "scene.pss:4:10: error: a mesh_camera takes no focal blur (aperture with blur_samples)");
  CHECK(error_line37("#declare S = sphere { 0, 1 }\nmesh { S }") ==
        "scene.pss:4:8: error: 'mesh { Identifier }' needs a declared mesh or mesh2, found a sphere");
}

TEST_CASE("mesh { Identifier }: a copy of a declared mesh, modified") {
  const Scene s = load37(std::string(kTwoFaces) + "mesh { M translate x pigment { rgb 1 } }");
  REQUIRE(s.objects.size() == 1);
  const AABB b = s.objects[0]->bounds();
  CHECK(b.lo.x() == doctest::Approx(1));
  CHECK(b.hi.x() == doctest::Approx(4));
}

TEST_CASE("light_source: projected_through") {
  const Scene s = load37("#declare W = sphere { <0, 3, 0>, 1 }\nlight_source { <0, 8, 0> rgb 1 projected_through { W } translate x }");
  REQUIRE(s.lights.size() == 1);
  REQUIRE(s.lights[0].projected_through);
  CHECK(s.objects.empty());  // not in the scene itself
  CHECK(s.lights[0].projected_through->bounds().lo.isApprox(Vec3(0, 2, -1)));  // moved with the light
  CHECK(error_line37("light_source { 0, 1 projected_through { sphere { 0, 1 } } projected_through { sphere { 0, 1 } } }") ==
        "scene.pss:3:59: error: a light_source takes only one projected_through");
}
