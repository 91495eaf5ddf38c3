// pavement: triangles 1 and 2, squares 1, 2 and 3 (both patterns) and hexagons 1, flat boxes
// with caulk colour maps seen from above, and a lit box of L trominoes.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 10, 0> direction -y right 8.4*x up 6.3*z }
light_source { <-10, 15, -15>, rgb 1 }
background { rgb <0.2, 0.3, 0.5> }

#declare Caulk = color_map { [0 rgb <0.9, 0.6, 0.2>] [0.6 rgb <0.7, 0.3, 0.1>] [0.75 rgb 0.9] [1 rgb 0.2] };
#declare Flat = finish { ambient 1 diffuse 0 };
#declare Sides = array[7] { 3, 3, 4, 4, 4, 4, 6 };
#declare Tiles = array[7] { 1, 2, 1, 2, 3, 3, 1 };
#declare Patterns = array[7] { 1, 1, 1, 1, 1, 2, 1 };
#for (K, 0, 6)
  #declare X = -3.15 + 2.1 * mod(K, 4);
  #declare Z = 1.6 - 3.1 * floor(K / 4);
  box { <X - 1, -0.1, Z - 1.45>, <X + 1, 0, Z + 1.45>
    pigment { pavement number_of_sides Sides[K] number_of_tiles Tiles[K] pattern Patterns[K]
              color_map { Caulk } scale 0.35 translate <X + 0.013, 0, Z + 0.021> }
    finish { Flat } }
#end
box { -1, 1 pigment { pavement number_of_sides 4 number_of_tiles 3 pattern 2 color_map { Caulk } scale 0.3 }
  finish { ambient 0.3 diffuse 0.7 } rotate <-30, 20, 0> scale 0.7 translate <3.15, 1, -1.5> }
