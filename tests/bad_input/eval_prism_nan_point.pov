// A NaN point in a prism.
// expect: tests/bad_input/eval_prism_nan_point.pov:6:25: error: values must be finite
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Zero = 0;
prism { 0, 1, 3, <0,0>, <1,0/Zero*0>, <1,1> }
