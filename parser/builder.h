// Turns the evaluated descriptions into the render-ready Scene: primitives with their world
// transforms, CSG nodes, textures propagated POV-Ray's way, lights collected.
#pragma once

#include <functional>
#include <string>

#include "core/scene.h"
#include "parser/evaluator.h"

namespace pss {

// find_file(name, folder, what): the scene language's search and read rule (file_access.h).
using FileFinder = std::function<FileLookup(const std::string&, const std::string&, const std::string&)>;

// Calls the shape factories; a ShapeError becomes a SceneError at the object's location.
Scene build_scene(SceneDesc desc, const FileFinder& find_file);

// The object of an object pattern (pigment { object { } }), built on its own: its inside is
// the pattern, it is not part of the scene.
std::shared_ptr<const Object> build_pattern_object(const ObjectDesc& d, const FileFinder& find_file);

}  // namespace pss
