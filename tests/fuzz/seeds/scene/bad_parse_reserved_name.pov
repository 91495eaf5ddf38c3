#version 3.7;
#declare feature_size = 2;
