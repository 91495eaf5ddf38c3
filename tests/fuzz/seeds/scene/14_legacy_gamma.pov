// Legacy scene: no #version and no assumed_gamma, so POV-Ray 3.7 uses 3.62 semantics with
// gamma correction off (linear values written un-encoded) and the legacy filter formula.
camera { location <0, 1.5, -5> look_at <0, 0.5, 0> }
light_source { <-5, 8, -6>, color rgb 1 }
background { color rgb <0.2, 0.4, 0.6> }

sphere { <-1.3, 0.8, 0>, 0.8 pigment { color rgb <1, 0.5, 0.25> } finish { phong 0.5 } }
sphere { <1.2, 0.8, 0>, 0.8 pigment { color rgb <0.5, 0.7, 1> } }
sphere { <0, 0.5, -1.5>, 0.5 pigment { rgbf <0.2, 1, 0.3, 0.6> } }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.2 } }
