// expect: tests/bad_input/limit_loop_budget.pov:7:5: error: scene exceeded 10000000 loop iterations and macro calls in total
// seconds: 120
#version 3.7;
// 1000 x 1000 x 100 iterations: each loop is under its own limit, the scene is over its budget.
#for (I, 1, 1000)
  #for (J, 1, 1000)
    #for (K, 1, 100)
    #end
  #end
#end
