# vigil-solve end to end: the solution file checked by an independent
# re-integration (check_solution.py), and bad arguments rejected.
set(solve $<TARGET_FILE:vigil-solve>)
set(check "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_solution.py")
set(out ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME vigil-solve.oncoming-file-is-a-rollout
  COMMAND sh -c "'${solve}' --scenario oncoming --t-adv 0 --out '${out}/on0.json' && ${check} '${out}/on0.json' --expect-status converged")
add_test(NAME vigil-solve.intersection-file-is-a-rollout
  COMMAND sh -c "'${solve}' --scenario intersection --t-adv 0.5 --steps 100 --out '${out}/in.json' && ${check} '${out}/in.json'")
add_test(NAME vigil-solve.warm-start-from-own-file
  COMMAND sh -c "'${solve}' --scenario oncoming --t-adv 0 --out '${out}/w0.json' && '${solve}' --scenario oncoming --t-adv 0 --warm-start '${out}/w0.json' --out '${out}/w1.json' && ${check} '${out}/w1.json' --expect-status converged")
set_tests_properties(vigil-solve.oncoming-file-is-a-rollout vigil-solve.intersection-file-is-a-rollout
  vigil-solve.warm-start-from-own-file PROPERTIES LABELS solver)

# Each bad command line must fail with exit code 2 and say what is wrong.
function(vigil_solve_rejects name pattern)
  add_test(NAME vigil-solve.rejects-${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_reject.sh "${pattern}" ${solve} ${ARGN})
  set_tests_properties(vigil-solve.rejects-${name} PROPERTIES LABELS unit)
endfunction()
vigil_solve_rejects(no-args "--scenario is required")
vigil_solve_rejects(unknown-scenario "unknown scenario" --scenario highway --t-adv 1 --out x.json)
vigil_solve_rejects(bad-number "--t-adv needs a number" --scenario oncoming --t-adv abc --out x.json)
vigil_solve_rejects(negative-t-adv "bad_window" --scenario oncoming --t-adv -1 --out ${out}/neg.json)
vigil_solve_rejects(t-adv-beyond-horizon "bad_window" --scenario oncoming --t-adv 16 --out ${out}/big.json)
vigil_solve_rejects(steps "--steps must be 100 or 150" --scenario oncoming --t-adv 1 --steps 120 --out x.json)
vigil_solve_rejects(missing-warm-file "cannot open warm-start file" --scenario oncoming --t-adv 0 --warm-start /nonexistent.json --out ${out}/x.json)
vigil_solve_rejects(unknown-option "unknown option --fast" --fast 1)
