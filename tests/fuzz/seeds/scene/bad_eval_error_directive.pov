#version 3.7;
#error concat("stopped by ", "the scene")
