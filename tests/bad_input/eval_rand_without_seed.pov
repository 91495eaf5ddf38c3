// expect: tests/bad_input/eval_rand_without_seed.pov:4:21: error: rand() needs a stream made by seed() (1 made so far)
#version 3.7;
#declare S = seed(1);
#declare X = rand(S + 1);
