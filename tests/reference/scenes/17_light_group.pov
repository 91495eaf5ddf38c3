// light_group: a group's lights light only its objects (the red wall and sphere); global_lights
// on lets the scene's light reach them too (the wall: red and blue), off (the default) keeps it
// away (the left group's sphere: green only). Every object casts shadows from every light,
// also an object outside a group from the group's light (the grey sphere on the red wall), and
// a group's object from a global light (on the floor). A copy of a declared group inside
// another takes the enclosing group's light too (measured on POV-Ray 3.7).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.5, -6> look_at <0, 0.3, 0> }
light_source { <3, 12, -4> rgb <0.3, 0.4, 1> }
plane { y, -1 pigment { rgb 0.8 } }
light_group {
  light_source { <-20, 3, -20> rgb <1, 0.2, 0.1> }
  plane { z, 1.5 pigment { rgb 1 } }
  sphere { <1.6, 0.8, 0>, 0.5 pigment { rgb 1 } finish { phong 0.6 } }
  global_lights on
}
light_group {
  light_source { <-5, 5, -10> rgb <0.2, 1, 0.2> }
  sphere { <-1.8, 0.2, -0.5>, 0.6 pigment { rgb 1 } }
}
#declare Lit = light_group {
  light_source { <5, 5, -10> rgb <0.8, 0.8, 0> }
  box { <-0.4, -1, -0.4>, <0.4, -0.2, 0.4> pigment { rgb 1 } }
}
light_group {
  light_source { <0, 10, -10> rgb <0, 0.3, 0.6> }
  object { Lit translate <0.2, 0, -1> }
}
sphere { <-0.3, 0.9, 0.6>, 0.4 pigment { rgb 0.5 } }
