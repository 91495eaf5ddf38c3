#include "parser/values.h"

namespace pss {

const char* kind_name(ValueKind k) {
  switch (k) {
    case ValueKind::Float: return "a float";
    case ValueKind::Vector: return "a vector";
    case ValueKind::Color: return "a colour";
    case ValueKind::String: return "a string";
    case ValueKind::Object: return "an object";
    case ValueKind::Texture: return "a texture";
    case ValueKind::Pigment: return "a pigment";
    case ValueKind::Finish: return "a finish";
    case ValueKind::Interior: return "an interior";
    case ValueKind::Macro: return "a macro";
    case ValueKind::Normal: return "a normal";
    case ValueKind::Material: return "a material";
    case ValueKind::ColorMap: return "a colour map";
    case ValueKind::PigmentMap: return "a pigment map";
    case ValueKind::NormalMap: return "a normal map";
    case ValueKind::SlopeMap: return "a slope map";
    case ValueKind::TextureMap: return "a texture map";
    case ValueKind::Function: return "a function";
    case ValueKind::Camera: return "a camera";
    case ValueKind::SkySphere: return "a sky_sphere";
    case ValueKind::Fog: return "a fog";
    case ValueKind::Array: return "an array";
    case ValueKind::Transform: return "a transform";
    case ValueKind::File: return "a file handle";
    case ValueKind::Spline: return "a spline";
  }
  return "a value";
}

std::shared_ptr<const Pigment> transformed(const std::shared_ptr<const Pigment>& p, const Transform& t) {
  return p->transformed(t, true);
}

std::shared_ptr<const Texture> transformed(const std::shared_ptr<const Texture>& tex, const Transform& t) {
  return tex->transformed(t, true);
}

}  // namespace pss
