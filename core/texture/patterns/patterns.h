// The factories of every pattern (one file per pattern family in this folder), registered in
// parser/texture/pattern_registry.cpp. Each reads its parameters by the names its registry entry
// gives them and throws PatternError on bad values.
#pragma once

#include <memory>

#include "core/texture/image_map.h"
#include "core/texture/pattern.h"
#include "core/texture/pattern_args.h"

namespace pss {

using PatternMaker = std::shared_ptr<const PatternFunction>(const PatternArgs&);

PatternMaker make_checker;                                                     // checker.cpp
PatternMaker make_hexagon, make_square, make_triangular, make_brick;           // blocks.cpp
PatternMaker make_gradient, make_onion, make_spherical, make_cylindrical;      // geometric.cpp
PatternMaker make_planar, make_boxed, make_leopard, make_radial;               // geometric.cpp
PatternMaker make_bozo, make_bumps, make_dents, make_granite, make_wrinkles;   // noise_patterns.cpp
PatternMaker make_marble, make_wood, make_agate, make_spiral1, make_spiral2;   // marble_wood.cpp
PatternMaker make_crackle, make_cells, make_facets;                            // crackle.cpp
PatternMaker make_mandel, make_julia, make_magnet;                             // fractals.cpp
PatternMaker make_ripples, make_waves, make_quilted;                           // waves.cpp
PatternMaker make_slope, make_aoi;                                             // surface.cpp
PatternMaker make_density_file;                                                // density_file.cpp
PatternMaker make_function_pattern;                                            // function.cpp
PatternMaker make_tiling;                                                      // tiling.cpp
PatternMaker make_pavement;                                                    // pavement.cpp

// image_pattern { } (and the pattern of image_map and bump_map): made by the parser from the
// image block, which the registry's parameters cannot express (image_pattern.cpp).
std::shared_ptr<const PatternFunction> make_image_pattern(std::shared_ptr<const ImageMap> image);
// material_map { }: the texture number (0 .. count-1) the image gives at the point.
std::shared_ptr<const PatternFunction> make_material_map_pattern(std::shared_ptr<const ImageMap> image, int count);
class Pigment;
std::shared_ptr<const PatternFunction> make_pigment_pattern(std::shared_ptr<const Pigment> pigment);  // pigment_pattern.cpp
class Object;
std::shared_ptr<const PatternFunction> make_object_pattern(std::shared_ptr<const Object> object);  // object_pattern.cpp

}  // namespace pss
