// mesh, mesh2 and polygon: shapes whose bodies are lists (vertex_vectors { }, triangle { },
// points), evaluated here into a mesh shape made once per evaluated object (declared copies
// share it). triangle and smooth_triangle alone are ordinary registry shapes.
#pragma once

#include <string>

#include "parser/ast.h"
#include "parser/values.h"

namespace pss {

class Evaluator;

bool is_mesh_keyword(const std::string& word);  // mesh, mesh2, polygon
void eval_mesh_object(Evaluator& ev, const Block& b, ObjectDesc& d);

}  // namespace pss
