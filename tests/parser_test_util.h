// Helpers for the parser tests: load an inline scene, reach its primitives, catch errors.
#pragma once

#include <doctest/doctest.h>

#include <string>

#include "core/object.h"
#include "csg/csg_node.h"
#include "parser/load_scene.h"

namespace pss::test {

// A 3.7 scene with assumed_gamma 1 around `body`, so no version warnings appear.
// s written n times in a row (long chains and deep nesting for the limit tests).
inline std::string repeat(const std::string& s, int n) {
  std::string r;
  for (int i = 0; i < n; ++i) r += s;
  return r;
}

inline std::string scene37(const std::string& body) {
  return "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n" + body;
}

inline Scene load37(const std::string& body, const ParseOptions& opt = {}) {
  return load_scene_string(scene37(body), "t.pss", opt);
}

// A pigment's colour at a world point (a fresh thread context per call: tests only).
inline Color pigment_at(const Pigment& p, const Vec3& world) {
  ThreadContext ctx;
  PatternPoint at;
  at.p = world;
  return p.eval(at, ctx);
}

inline Primitive& prim(const Scene& s, size_t i = 0) {
  REQUIRE(i < s.objects.size());
  auto* p = dynamic_cast<Primitive*>(s.objects[i].get());
  REQUIRE(p != nullptr);
  return *p;
}

// The pigment of a scene's i-th primitive (which must have one).
inline const Pigment& pigment_of(const Scene& s, size_t i) {
  const Primitive& p = prim(s, i);
  REQUIRE(p.texture);
  REQUIRE(p.texture->pigment);
  return *p.texture->pigment;
}

inline CsgNode& csg(const Scene& s, size_t i = 0) {
  REQUIRE(i < s.objects.size());
  auto* c = dynamic_cast<CsgNode*>(s.objects[i].get());
  REQUIRE(c != nullptr);
  return *c;
}

// The shape of the scene's first object.
inline const Shape& shape_of(const Scene& s) { return prim(s, 0).shape(); }

inline Primitive& child_prim(const CsgNode& n, size_t i) {
  REQUIRE(i < n.children().size());
  auto* p = dynamic_cast<Primitive*>(n.children()[i].get());
  REQUIRE(p != nullptr);
  return *p;
}

// The error message a scene text produces (empty when it loads).
inline std::string error_of(const std::string& text, const std::string& name = "scene.pss",
                            const ParseOptions& opt = {}) {
  try {
    load_scene_string(text, name, opt);
  } catch (const SceneError& e) {
    return e.what();
  }
  return {};
}

// The error line of the message a 3.7 scene around `body` produces (location and text, without
// warnings before it or the quoted source after it); the whole message when it has none.
inline std::string error_line37(const std::string& body) {
  const std::string e = error_of(scene37(body));
  const size_t at = e.find(": error: ");
  if (at == std::string::npos) return e;
  const size_t start = e.rfind('\n', at);
  const size_t from = start == std::string::npos ? 0 : start + 1;
  return e.substr(from, e.find('\n', at) - from);
}

// Evaluates a vector expression through a light position (floats are promoted).
inline Vec3 eval_vec(const std::string& expr, const std::string& decls = "") {
  Scene s = load37(decls + "\nlight_source { " + expr + ", rgb 1 }\n");
  REQUIRE(s.lights.size() == 1);
  return s.lights[0].position;
}
inline double eval_num(const std::string& expr, const std::string& decls = "") {
  return eval_vec("<" + expr + ", 0, 0>", decls).x();
}

}  // namespace pss::test
