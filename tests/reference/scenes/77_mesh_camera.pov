// mesh_camera: distribution 0, 2 rays per pixel (a declared mesh twice, the second copy moved
// and turned), max_distance, location.z moving each ray's start along its face normal.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare W = 160;
#declare H = 120;
// Face (i, j): a small triangle across the pinhole ray of pixel (i, j) at distance 1, its
// vertices on the unit sphere, so its normal is close to that ray.
#declare Pinhole = mesh {
  #declare J = 0;
  #while (J < H)
    #declare I = 0;
    #while (I < W)
      #declare C = <((I + 0.5) / W - 0.5) * 4 / 3, 0.5 - (J + 0.5) / H, 1.2>;
      #declare D = 0.5 / H;
      triangle { vnormalize(C + <0, 2 * D, 0>), vnormalize(C + <D, -D, 0>), vnormalize(C + <-D, -D, 0>) }
      #declare I = I + 1;
    #end
    #declare J = J + 1;
  #end
}
camera {
  mesh_camera { 2 0 14
    mesh { Pinhole translate <0, 1.5, -5> }
    mesh { Pinhole rotate y * 4 translate <0.15, 1.5, -5> }
  }
  location <0, 0, 0.5>
}
light_source { <3, 6, -4> rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.7, 0.5>] [1 rgb <0.2, 0.4, 1>] } } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
sphere { <0, 1, 0>, 0.8 pigment { rgb <1, 0.3, 0.2> } }
box { <-2.5, 0, 1>, <-1.5, 2, 2> pigment { rgb <0.2, 1, 0.3> } }
sphere { <1.5, 0.5, 12>, 1.5 pigment { rgb <0.3, 0.3, 1> } }
