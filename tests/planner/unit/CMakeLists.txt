# Unit tests: each piece of the math against finite differences or an
# independent reference (math.md §1-§6).
vigil_test(vigil-test-dynamics unit dynamics_test.cpp)
vigil_test(vigil-test-costs unit costs_test.cpp constraints_test.cpp)
vigil_test(vigil-test-lq unit lq_nash_test.cpp)
vigil_test(vigil-test-lane-bends unit lane_bends_test.cpp)
