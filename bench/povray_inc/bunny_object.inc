// bench/compare.sh, POV-Ray side: the same bunny as a 69,451-triangle mesh2 with vertex
// normals and inside_vector (a solid for CSG), made by bench/make_bunny_mesh2.py.
#include "bunny_mesh2.inc"
