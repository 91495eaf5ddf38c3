// sky_sphere, fog, the camera projections and focal blur, declared cameras/skies/fogs, and
// the light types (spotlight, cylinder, parallel, looks_like): what the parser makes of each
// keyword, and its errors (exact messages).
#include <cmath>

#include "core/cameras/focal_blur.h"
#include "core/thread_context.h"
#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("parser sky_sphere: layers, transforms, emission, declared") {
  Scene s = load37(
      "#declare S = sky_sphere { pigment { rgb <1, 0, 0> } pigment { rgbt <0, 0, 1, 0.5> } "
      "rotate y * 90 emission 2 }\n"
      "sky_sphere { S scale 2 }");
  REQUIRE(s.sky);
  CHECK(s.sky->pigments.size() == 2);
  CHECK((s.sky->emission == RGB::Constant(2)).all());
  CHECK(s.sky->xf.point(Vec3(1, 0, 0)).isApprox(Vec3(0, 0, -2)));
  CHECK(!s.sky->legacy_layers);
  // Top layer: half blue over red, scaled by emission; the layer lets 0.5 of red through.
  ThreadContext ctx;
  const RGB c = s.sky->color(Vec3(0, 1, 0), RGB::Zero(), ctx);
  CHECK(c[0] == doctest::Approx(2 * 0.5));
  CHECK(c[2] == doctest::Approx(2 * 0.5));
  // The last sky_sphere is the one used.
  Scene t = load37("sky_sphere { pigment { rgb 1 } } sky_sphere { pigment { rgb 0.5 } pigment { rgb 0.2 } }");
  CHECK(t.sky->pigments.size() == 2);
}

TEST_CASE("parser sky_sphere: errors") {
  CHECK(error_line37("sky_sphere { }") == "scene.pss:3:1: error: sky_sphere needs at least one pigment");
  CHECK(error_line37("sky_sphere { pigment { rgb 1 } finish { ambient 1 } }") ==
        "scene.pss:3:32: error: 'finish' is not allowed inside 'sky_sphere'");
  CHECK(error_line37("#declare F = fog { distance 3 }\nsky_sphere { F }") ==
        "scene.pss:4:14: error: unexpected expression inside 'sky_sphere'");
}

TEST_CASE("parser fog: every keyword") {
  Scene s = load37(
      "fog { fog_type 2 distance 5 color rgbft <0.1, 0.2, 0.3, 0.4, 0.5> fog_offset 1 fog_alt 2 "
      "up <0, 2, 0> turbulence <1, 2, 3> turb_depth 0.3 octaves 20 omega 0.4 lambda 3 rotate z * 90 }\n"
      "fog { 7 rgb 1 }");
  REQUIRE(s.fogs.size() == 2);
  const Fog& f = s.fogs[0];
  CHECK(f.type == Fog::Type::Ground);
  CHECK(f.distance == 5);
  CHECK(f.color.filter == doctest::Approx(0.4));
  CHECK(f.color.transmit == doctest::Approx(0.5));
  CHECK(f.offset == 1);
  CHECK(f.alt == 2);
  CHECK(f.up.isApprox(Vec3(-1, 0, 0)));  // unit, turned by the rotate after it
  CHECK(f.turbulent);
  CHECK(f.turbulence.amount.isApprox(Vec3(1, 2, 3)));
  CHECK(f.turb_depth == doctest::Approx(0.3));
  CHECK(f.turbulence.octaves == 10);  // POV-Ray clamps to 10
  CHECK(f.turbulence.omega == doctest::Approx(0.4));
  CHECK(f.turbulence.lambda == doctest::Approx(3));
  CHECK(s.fogs[1].distance == 7);  // a bare float is the distance
  CHECK(s.fogs[1].type == Fog::Type::Constant);
  Scene t = load37("#declare F = fog { distance 3 rgb 0.5 }\nfog { F fog_type 1 }");
  CHECK(t.fogs[0].distance == 3);
}

TEST_CASE("parser fog: constant fog attenuation is exp(-d / distance)") {
  Scene s = load37("fog { distance 2 rgb <1, 0, 0> }");
  const Ray r{Vec3::Zero(), Vec3::UnitZ()};
  const RGB c = apply_fogs(s.fogs, r, 2.0, RGB(0, 1, 0));
  const double k = std::exp(-1.0);
  CHECK(c[0] == doctest::Approx(1 - k));
  CHECK(c[1] == doctest::Approx(k));
  // Ground fog below fog_offset has full density; transmit floors the attenuation.
  Scene g = load37("fog { fog_type 2 distance 1 fog_offset 10 fog_alt 1 rgbt <0, 0, 0, 0.25> }");
  CHECK(apply_fogs(g.fogs, r, 100.0, RGB::Ones())[1] == doctest::Approx(0.25));
}

TEST_CASE("parser fog: errors") {
  CHECK(error_line37("fog { fog_type 3 }") == "scene.pss:3:16: error: fog_type must be 1 (constant) or 2 (ground fog)");
  CHECK(error_line37("fog { fog_type 2 distance 1 }") ==
        "scene.pss:3:1: error: ground fog (fog_type 2) needs a fog_alt other than 0");
  CHECK(error_line37("fog { up 0 }") == "scene.pss:3:1: error: fog up vector must not be zero");
  CHECK(error_line37("fog { pigment { rgb 1 } }") == "scene.pss:3:7: error: 'pigment' is not allowed inside 'fog'");
}

TEST_CASE("parser camera: projections and their angles") {
  CHECK(load37("camera { fisheye angle 200 }").camera.type == Camera::Type::Fisheye);
  CHECK(load37("camera { fisheye angle 200 }").camera.angle == 200);
  CHECK(load37("camera { ultra_wide_angle }").camera.type == Camera::Type::UltraWideAngle);
  CHECK(load37("camera { omnimax }").camera.type == Camera::Type::Omnimax);
  CHECK(load37("camera { panoramic }").camera.type == Camera::Type::Panoramic);
  CHECK(load37("camera { cylinder 1 }").camera.type == Camera::Type::Cylinder1);
  CHECK(load37("camera { cylinder 4 angle 90 }").camera.type == Camera::Type::Cylinder4);
  // A non-perspective angle leaves the direction alone.
  CHECK(load37("camera { cylinder 2 angle 120 }").camera.direction.isApprox(Vec3(0, 0, 1)));
  Scene sp = load37("camera { spherical angle 300, 120 }");
  CHECK(sp.camera.type == Camera::Type::Spherical);
  CHECK(sp.camera.angle == 300);
  CHECK(sp.camera.v_angle == 120);
  CHECK(load37("camera { spherical angle 200 }").camera.v_angle == 100);  // half the first
  CHECK(load37("camera { spherical }").camera.angle == 360);
  CHECK(load37("camera { spherical }").camera.v_angle == 180);
}

TEST_CASE("parser camera: projection rays") {
  Ray r;
  Camera fe = load37("camera { fisheye angle 180 right x up y }").camera;
  REQUIRE(fe.make_ray(0.5, 0, r));  // the circle's edge: 90 degrees off the axis
  CHECK(r.dir.isApprox(Vec3(1, 0, 0)));
  CHECK(!fe.make_ray(0.5, 0.5, r));  // a corner is outside the circle
  Camera sp = load37("camera { spherical angle 360, 180 }").camera;
  REQUIRE(sp.make_ray(0.25, 0, r));  // a quarter of the way round: to the right
  CHECK(r.dir.isApprox(Vec3(1, 0, 0)));
  REQUIRE(sp.make_ray(0, 0.5, r));  // the top edge is the zenith
  CHECK(r.dir.isApprox(Vec3(0, 1, 0)));
  Camera c3 = load37("camera { cylinder 3 up 4*y angle 180 }").camera;
  REQUIRE(c3.make_ray(0, 0.5, r));  // type 3 moves the viewpoint along the axis
  CHECK(r.origin.isApprox(Vec3(0, 2, 0)));
  CHECK(r.dir.isApprox(Vec3(0, 0, 1)));
}

TEST_CASE("parser camera: declared camera, transforms only after it") {
  Scene s = load37("#declare C = camera { location <0, 0, -5> look_at 0 angle 60 }\ncamera { C translate x }");
  CHECK(s.camera.location.isApprox(Vec3(1, 0, -5)));
  CHECK(error_line37("#declare C = camera { location -5*z }\ncamera { C angle 20 }") ==
        "scene.pss:4:12: error: 'angle' cannot follow a declared camera (only transforms can)");
  CHECK(error_line37("#declare F = fog { distance 3 }\ncamera { F }") ==
        "scene.pss:4:10: error: unexpected expression inside 'camera'");
}

TEST_CASE("parser camera: focal blur and normal") {
  Scene s = load37("camera { aperture 0.5 focal_point <0, 0, 4> blur_samples 5, 40 confidence 0.95 "
                   "variance 1/1000 normal { bumps 0.3 } }");
  const Camera& c = s.camera;
  CHECK(c.focal_blur());
  CHECK(c.aperture == 0.5);
  CHECK(c.focal_point.isApprox(Vec3(0, 0, 4)));
  CHECK(c.blur_samples_min == 5);
  CHECK(c.blur_samples == 40);
  CHECK(c.confidence == doctest::Approx(0.95));
  CHECK(c.variance == doctest::Approx(0.001));
  CHECK(c.normal != nullptr);
  CHECK(load37("camera { blur_samples 9 variance 1 }").camera.variance == doctest::Approx(1.0 / 128));
  // A lens ray starts on the lens and meets the unblurred ray at the focal distance.
  const Ray centre{c.location, Vec3::UnitZ()};
  const Ray lens = through_lens(c, centre, 1, 0);
  CHECK(lens.origin.isApprox(Vec3(0.25, 0, 0)));
  CHECK((lens.origin + lens.dir * (4.0 / lens.dir.z())).isApprox(Vec3(0, 0, 4)));
}

TEST_CASE("parser camera: errors") {
  CHECK(error_line37("camera { cylinder 5 }") == "scene.pss:3:19: error: camera 'cylinder' takes a type of 1, 2, 3 or 4");
  CHECK(error_line37("camera { fisheye angle 400 }") ==
        "scene.pss:3:24: error: camera angle must be between 0 and 360 degrees");
  CHECK(error_line37("camera { angle 180 }") == "scene.pss:3:16: error: camera angle must be between 0 and 180 degrees");
  CHECK(error_line37("camera { aperture -1 }") == "scene.pss:3:19: error: camera aperture must not be negative");
  CHECK(error_line37("camera { blur_samples 0 }") == "scene.pss:3:23: error: blur_samples must be between 1 and 4096");
  CHECK(error_line37("camera { blur_samples 9, 4 }") ==
        "scene.pss:3:23: error: blur_samples: the minimum must not exceed the maximum");
  CHECK(error_line37("camera { confidence 1 }") ==
        "scene.pss:3:21: error: camera confidence must be at least 0 and less than 1");
  CHECK(error_line37("camera { variance 2 }") == "scene.pss:3:19: error: camera variance must be between 0 and 1");
}

TEST_CASE("parser lights: spotlight, cylinder, parallel, looks_like") {
  Scene s = load37(
      "light_source { <0, 10, 0> rgb 1 spotlight point_at 0 radius 10 falloff 20 tightness 5 }\n"
      "light_source { <0, 10, 0> rgb 1 cylinder point_at 0 }\n"
      "light_source { <0, 10, 0> rgb 1 parallel point_at <0, 0, 1> translate x media_interaction off "
      "media_attenuation on }\n"
      "light_source { <1, 2, 3> rgb 1 looks_like { sphere { 0, 0.5 } } }");
  REQUIRE(s.lights.size() == 4);
  const Light& spot = s.lights[0];
  CHECK(spot.kind == Light::Kind::Spot);
  CHECK(spot.axis.isApprox(Vec3(0, -1, 0)));
  CHECK(spot.radius == 10);
  CHECK(spot.falloff == 20);
  CHECK(spot.tightness == 5);
  // Inside the hot spot: cos^5 of the angle; past the falloff: none.
  const double a = 5 * kPi / 180;
  CHECK(spot.beam(Vec3(10 * std::tan(a), 0, 0)) == doctest::Approx(std::pow(std::cos(a), 5)));
  CHECK(spot.beam(Vec3(10, 0, 0)) == 0);
  const Light& cyl = s.lights[1];
  CHECK(cyl.kind == Light::Kind::Cylinder);
  CHECK(cyl.radius == 0.75);  // the cylinder's own defaults
  CHECK(cyl.falloff == 1);
  CHECK(cyl.beam(Vec3(0.5, 0, 0)) == 1);
  CHECK(cyl.beam(Vec3(1.5, 0, 0)) == 0);
  const Light& par = s.lights[2];
  CHECK(par.parallel);
  CHECK(par.point_at.isApprox(Vec3(1, 0, 1)));  // moved with the light
  CHECK(par.axis.isApprox(Vec3(0, -10, 1).normalized()));
  // looks_like: the shape at the light's position, casting no shadow.
  REQUIRE(s.objects.size() == 1);
  const Primitive& shape = prim(s, 0);
  CHECK(shape.no_shadow);
  CHECK((0.5 * (shape.bounds().lo + shape.bounds().hi)).isApprox(Vec3(1, 2, 3)));
}

TEST_CASE("parser lights: errors") {
  CHECK(error_line37("light_source { 0, 1 cylinder falloff 0 }") ==
        "scene.pss:3:1: error: a cylinder light needs a falloff greater than 0");
  CHECK(error_line37("light_source { 0, 1 radius 1/0 }") == "scene.pss:3:29: error: light_source radius must be finite");
  CHECK(error_line37("light_source { 0, 1 looks_like { pigment { rgb 1 } } }") ==
        "scene.pss:3:34: error: expected an object identifier or an object first in 'object'");
}

TEST_CASE("parser rainbow: keywords, arc and errors") {
  Scene s = load37("rainbow { direction <0, 0, 2> angle 40 width 10 distance 50 jitter 0.1 up <0, 1, 1> "
                   "arc_angle 120 falloff_angle 30 color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } }");
  REQUIRE(s.rainbows.size() == 1);
  const Rainbow& r = s.rainbows[0];
  CHECK(r.antisolar.isApprox(Vec3(0, 0, 1)));
  CHECK(r.up.isApprox(Vec3(0, 1, 0)));  // made perpendicular to the direction
  CHECK(r.angle == doctest::Approx(35 * kPi / 180));  // the inner edge: angle - width / 2
  CHECK(r.width == doctest::Approx(10 * kPi / 180));
  CHECK(r.distance == 50);
  CHECK(r.arc_half == doctest::Approx(kPi / 3));
  CHECK(r.falloff_half == doctest::Approx(kPi / 12));
  // A ray at 40 degrees straight up from the axis sees the middle of the map, fully (the
  // background is a long way off).
  const double a = 40 * kPi / 180;
  Scene t = load37("rainbow { direction z angle 40 width 10 color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } }");
  const Ray up_ray{Vec3::Zero(), Vec3(0, std::sin(a), std::cos(a))};
  const RGB c = apply_rainbows(t.rainbows, up_ray, kFogMissDistance, RGB::Zero());
  CHECK(c[0] == doctest::Approx(0.5));
  CHECK(c[2] == doctest::Approx(0.5));
  CHECK(error_line37("rainbow { direction z angle 40 width 5 }") == "scene.pss:3:1: error: rainbow needs a color_map");
  CHECK(error_line37("rainbow { direction y up y color_map { [0 rgb 1] } }") ==
        "scene.pss:3:1: error: rainbow up and direction vectors must not be parallel");
  CHECK(error_line37("rainbow { direction z arc_angle 90 falloff_angle 100 color_map { [0 rgb 1] } }") ==
        "scene.pss:3:50: error: rainbow falloff_angle must not exceed arc_angle");
  CHECK(error_line37("rainbow { direction z arc_angle 400 color_map { [0 rgb 1] } }") ==
        "scene.pss:3:33: error: rainbow arc_angle must be between 0 and 360 degrees");
}

TEST_CASE("parser lights: media_attenuation dims a light by the fog on its way") {
  Scene s = load37("light_source { 0, 1 media_attenuation } light_source { 0, 1 media_attenuation off }\n"
                   "fog { distance 2 rgbf <1, 0, 0, 0.5> }");
  CHECK(s.lights[0].media_attenuation);
  CHECK(!s.lights[1].media_attenuation);
  const RGB t = fog_transmittance(s.fogs, {Vec3::Zero(), Vec3::UnitX()}, 2.0);
  const double k = std::exp(-1.0);
  CHECK(t[0] == doctest::Approx(k));        // filter: the red light passes the red fog
  CHECK(t[1] == doctest::Approx(k * 0.5));  // and half of the other colours
}
