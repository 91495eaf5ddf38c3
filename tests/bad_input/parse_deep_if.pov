// expect: tests/bad_input/parse_deep_if.pov:257:6: error: nesting too deep (limit 256)
#version 3.7;
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
