# Whole games at every T_adv of the paper's sweeps (scenarios.md).
vigil_test(vigil-test-oncoming-sweep solver oncoming_sweep_test.cpp)
vigil_test(vigil-test-intersection-sweep solver intersection_sweep_test.cpp)
