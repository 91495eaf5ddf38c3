#version 3.7;
Ball(1)
