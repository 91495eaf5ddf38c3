// finish and interior keywords: variable reflection, albedo, backside diffuse, crand,
// conserve_energy, irid, interior fading, dispersion, caustics; and their errors.
#include <doctest/doctest.h>

#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("parser finish: variable reflection") {
  Scene s = load37(R"(
sphere { 0, 1 finish { reflection { 1 fresnel } } }
sphere { 0, 1 finish { reflection { 0.1, rgb <0.5, 0.6, 0.7> fresnel on falloff 2 exponent 0.5 metallic 0.3 } } }
sphere { 0, 1 finish { reflection { 0.4 metallic } reflection_exponent 2 } }
sphere { 0, 1 finish { reflection { 0.2 0.8 fresnel off } } }
)");
  const Finish& a = prim(s, 0).texture->finish;
  CHECK((a.reflection == RGB::Ones()).all());
  CHECK((a.reflection_min == RGB::Zero()).all());
  CHECK(a.reflection_variable);  // one colour with fresnel: the maximum over a minimum of 0
  CHECK(a.reflection_fresnel);
  const Finish& b = prim(s, 1).texture->finish;
  CHECK((b.reflection_min == RGB::Constant(0.1)).all());
  CHECK((b.reflection == RGB(0.5, 0.6, 0.7)).all());
  CHECK(b.reflection_falloff == 2);
  CHECK(b.reflection_exponent == 0.5);
  CHECK(b.reflection_metallic == 0.3);
  const Finish& c = prim(s, 2).texture->finish;
  CHECK(!c.reflection_variable);
  CHECK(c.reflection_metallic == 1);
  CHECK(c.reflection_exponent == 2);
  const Finish& d = prim(s, 3).texture->finish;
  CHECK(d.reflection_variable);
  CHECK(!d.reflection_fresnel);
  CHECK((d.reflection_min == RGB::Constant(0.2)).all());
  CHECK((d.reflection == RGB::Constant(0.8)).all());
}

TEST_CASE("parser finish: albedo, backside diffuse, crand, conserve_energy, irid") {
  Scene s = load37(R"(
sphere { 0, 1 finish { diffuse albedo 0.7, 0.2 phong albedo 0.3 specular albedo 0.4 crand 0.05 conserve_energy } }
sphere { 0, 1 finish { diffuse 0.5, 0.25 irid { 0.35 thickness 0.4 turbulence 0.2 } } }
sphere { 0, 1 finish { diffuse 0.5 phong 0.3 } }
)");
  const Finish& a = prim(s, 0).texture->finish;
  CHECK(a.diffuse == 0.7);
  CHECK(a.diffuse_back == 0.2);
  CHECK(a.diffuse_albedo);
  CHECK(a.phong == 0.3);
  CHECK(a.phong_albedo);
  CHECK(a.specular == 0.4);
  CHECK(a.specular_albedo);
  CHECK(a.crand == 0.05);
  CHECK(a.conserve_energy);
  const Finish& b = prim(s, 1).texture->finish;
  CHECK(b.diffuse_back == 0.25);
  CHECK(!b.diffuse_albedo);
  CHECK(b.irid == 0.35);
  CHECK(b.irid_thickness == 0.4);
  CHECK(b.irid_turbulence == 0.2);
  CHECK((s.globals.irid_wavelength == RGB(0.70, 0.52, 0.48)).all());  // POV-Ray's default
  Scene w = load37("global_settings { irid_wavelength rgbf <0.35, 0.6, 1.1, 0.5> }");
  CHECK((w.globals.irid_wavelength == RGB(0.35, 0.6, 1.1)).all());  // filter is ignored
  const Finish& c = prim(s, 2).texture->finish;
  CHECK(c.diffuse_back == 0);
  CHECK(!c.phong_albedo);
  CHECK(!c.conserve_energy);
}

TEST_CASE("parser interior: fading, dispersion, caustics") {
  Scene s = load37(R"(
sphere { 0, 1 interior { ior 1.5 fade_distance 2 fade_power 1001 fade_color <0.5, 0.2, 0.1>
                         dispersion 1.02 dispersion_samples 12 caustics 0.8 } }
sphere { 0, 1 interior { fade_colour rgb 0.3 } }
)");
  const Interior& a = *prim(s, 0).interior;
  CHECK(a.ior == 1.5);
  CHECK(a.fade_distance == 2);
  CHECK(a.fade_power == 1001);
  CHECK((a.fade_color == RGB(0.5, 0.2, 0.1)).all());
  CHECK(a.dispersion == 1.02);
  CHECK(a.dispersion_samples == 12);
  CHECK(a.caustics == 0.8);
  CHECK((prim(s, 1).interior->fade_color == RGB::Constant(0.3)).all());
}

TEST_CASE("parser finish and interior: errors") {
  auto err = [](const std::string& body) { return error_of(scene37(body), "f.pov"); };
  CHECK(err("sphere { 0, 1 finish { reflection { 1 exponent 0 } } }") ==
        "f.pov:3:48: error: reflection exponent must be positive\n"
        "sphere { 0, 1 finish { reflection { 1 exponent 0 } } }\n"
        "                                               ^");
  CHECK(err("sphere { 0, 1 finish { reflection_exponent -1 } }").find(
            "f.pov:3:44: error: reflection_exponent must be positive") == 0);
  CHECK(err("sphere { 0, 1 finish { reflection { fresnel } } }").find(
            "f.pov:3:24: error: reflection { } needs a reflection colour") == 0);
  CHECK(err("sphere { 0, 1 finish { crand -0.1 } }").find("f.pov:3:30: error: crand must not be negative") == 0);
  CHECK(err("sphere { 0, 1 finish { irid { thickness 0.2 } } }").find("f.pov:3:24: error: irid { } needs an amount") == 0);
  CHECK(err("sphere { 0, 1 finish { irid { 0.2 0.3 } } }").find("f.pov:3:35: error: irid takes one amount") == 0);
  CHECK(err("sphere { 0, 1 finish { irid { 0.2 falloff 1 } } }").find(
            "f.pov:3:35: error: 'falloff' is not allowed inside 'irid'") == 0);
  CHECK(err("global_settings { irid_wavelength rgb <0.7, 0, 0.5> }").find(
            "f.pov:3:35: error: irid_wavelength must have no component equal to 0") == 0);
  CHECK(err("sphere { 0, 1 interior { fade_power -2 } }").find(
            "f.pov:3:37: error: fade_power must not be negative") == 0);
  CHECK(err("sphere { 0, 1 interior { dispersion 0 } }").find("f.pov:3:37: error: dispersion must be positive") == 0);
  CHECK(err("sphere { 0, 1 interior { dispersion_samples 1 } }").find(
            "f.pov:3:45: error: dispersion_samples must be between 2 and 100") == 0);
  CHECK(err("sphere { 0, 1 interior { fade_distance 1/0 } }").find(
            "f.pov:3:41: error: fade_distance must be finite") != std::string::npos);
}
