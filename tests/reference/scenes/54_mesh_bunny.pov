// The Stanford bunny (bench/data/bunny_mesh.ply, 69,451 flat triangles) as a solid mesh, once
// whole and once with a box cut out of it (difference: the cut faces show). POV-Ray reads it
// as the mesh2 that make_references.sh writes with bench/make_bunny_mesh2.py --flat; pssray
// reads the same file here as a file mesh, and as that mesh2 in tests/test_render_mesh.cpp.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#if (file_exists("bunny_mesh2_flat.inc"))
  #include "bunny_mesh2_flat.inc"
#else
  #declare Bunny = mesh { "bench/data/bunny_mesh.ply" inside_vector <0, 0, 1> }
#end
camera { location <0, 1.6, -3.8> look_at <0, 0.6, 0> angle 48 }
light_source { <-4, 8, -6>, rgb 1 }
background { rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { checker rgb 0.85, rgb 0.55 scale 0.5 } }
object { Bunny translate <0.017, -0.033, 0> scale 8 translate <-0.75, 0, 0>
  pigment { rgb <0.9, 0.75, 0.6> } finish { phong 0.4 } }
difference {
  object { Bunny translate <0.017, -0.033, 0> scale 8 }
  box { <-2, 0.5, -2>, <0, 2, 2> rotate y*-30 }
  translate <0.85, 0, 0>
  pigment { rgb <0.6, 0.8, 0.9> } finish { phong 0.4 } }
