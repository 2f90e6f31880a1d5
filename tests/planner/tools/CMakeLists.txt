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
add_test(NAME vigil-solve.cold-start-others-keep-lanes
  COMMAND sh -c "'${solve}' --scenario intersection --t-adv 0.5 --cold-start others-keep-lanes --out '${out}/keep.json' && ${check} '${out}/keep.json' --expect-status converged")
# The intersection's own start is the benign prediction: asked for settling,
# the solve must take settling's path (171 iterations at T_adv 0.5 s
# against 113), not the game's.
add_test(NAME vigil-solve.cold-start-settle-overrides-the-game
  COMMAND sh -c "'${solve}' --scenario intersection --t-adv 0.5 --out '${out}/own.json' && '${solve}' --scenario intersection --t-adv 0.5 --cold-start settle --out '${out}/settle.json' && /usr/bin/python3 -c \"import json, sys; its = [json.load(open(f))['iterations'] for f in sys.argv[1:]]; print(its); sys.exit(its[0] == its[1])\" '${out}/own.json' '${out}/settle.json'")
set_tests_properties(vigil-solve.oncoming-file-is-a-rollout vigil-solve.intersection-file-is-a-rollout
  vigil-solve.warm-start-from-own-file vigil-solve.cold-start-others-keep-lanes
  vigil-solve.cold-start-settle-overrides-the-game PROPERTIES LABELS solver)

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
vigil_solve_rejects(zero-tol-x "--tol-x needs a positive number" --scenario oncoming --t-adv 0 --tol-x 0 --out x.json)
vigil_solve_rejects(cold-start "--cold-start is settle or others-keep-lanes" --scenario oncoming --t-adv 0 --cold-start lanes --out x.json)
vigil_solve_rejects(step-floor-above-1 "--polish-step-floor needs a number in (0, 1]" --scenario oncoming --t-adv 0 --polish-step-floor 2 --out x.json)

# Scenario files (README "Scenario files"). The checked-in files are what
# --dump-scenario writes (they never drift from the headers); a file solves
# number for number like its built-in; an edited file changes the plan; a
# bad file is exit code 2, a message naming the JSON path, and no output.
set(scenarios ${PROJECT_SOURCE_DIR}/sim_mujoco/scenarios)
set(compare "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_solutions.py")
set(edit "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/support/edit_json.py")
set(expect_failure ${PROJECT_SOURCE_DIR}/tests/support/expect_failure.sh)
foreach(game oncoming intersection)
  add_test(NAME vigil-solve.dump-scenario-${game}-is-the-checked-in-file
    COMMAND sh -c "'${solve}' --dump-scenario ${game} --out '${out}/dump-${game}.json' && cmp '${out}/dump-${game}.json' '${scenarios}/${game}.json'")
  set_tests_properties(vigil-solve.dump-scenario-${game}-is-the-checked-in-file PROPERTIES LABELS unit)
endforeach()
add_test(NAME vigil-solve.oncoming-scenario-file-solves-like-the-builtin
  COMMAND sh -c "'${solve}' --scenario oncoming --t-adv 2.5 --max-iterations 20 --out '${out}/on-builtin.json' && '${solve}' --scenario-file '${scenarios}/oncoming.json' --max-iterations 20 --out '${out}/on-file.json' && ${compare} same '${out}/on-builtin.json' '${out}/on-file.json' && ${check} '${out}/on-file.json'")
add_test(NAME vigil-solve.intersection-scenario-file-solves-like-the-builtin
  COMMAND sh -c "'${solve}' --scenario intersection --t-adv 0.5 --steps 100 --max-iterations 10 --out '${out}/in-builtin.json' && '${solve}' --scenario-file '${scenarios}/intersection.json' --t-adv 0.5 --steps 100 --max-iterations 10 --out '${out}/in-file.json' && ${compare} same '${out}/in-builtin.json' '${out}/in-file.json'")
# The oncoming car's lane moved 1.5 m outward, and the ego starting 5 m further back.
add_test(NAME vigil-solve.edited-scenario-file-changes-the-plan
  COMMAND sh -c "${edit} '${scenarios}/oncoming.json' '${out}/on-edited-scenario.json' 'players.1.lane.points_m=[[-3.0,1000.0],[-3.0,-1000.0]]' 'players.0.x0.1=-20.0' && '${solve}' --scenario-file '${out}/on-edited-scenario.json' --t-adv 0 --max-iterations 20 --out '${out}/on-edited.json' && '${solve}' --scenario oncoming --t-adv 0 --max-iterations 20 --out '${out}/on-unedited.json' && ${compare} differ '${out}/on-unedited.json' '${out}/on-edited.json' && /usr/bin/python3 -c \"import json,sys; x=json.load(open('${out}/on-edited.json'))['x'][0]; sys.exit(0 if x[1] == -20.0 else 'x0 p_y is %r, not -20' % x[1])\"")
# A start at 1e5 m/s leaves the bounded region in the first rollout: the
# file says diverged and carries no plan (no zeros posing as one).
add_test(NAME vigil-solve.diverged-solve-writes-no-plan
  COMMAND sh -c "${edit} '${scenarios}/oncoming.json' '${out}/runaway-scenario.json' 'players.0.x0.3=1e5' && '${solve}' --scenario-file '${out}/runaway-scenario.json' --t-adv 0 --out '${out}/runaway.json' && ${check} '${out}/runaway.json' --expect-status diverged")
set_tests_properties(vigil-solve.diverged-solve-writes-no-plan PROPERTIES LABELS unit)
set_tests_properties(vigil-solve.oncoming-scenario-file-solves-like-the-builtin
  vigil-solve.intersection-scenario-file-solves-like-the-builtin
  vigil-solve.edited-scenario-file-changes-the-plan PROPERTIES LABELS solver)

# scenario_rejects(NAME REGEX EDIT...): the oncoming file with the edits is
# refused with the message, and no solution file appears.
function(scenario_rejects name regex)
  set(bad ${out}/bad-${name}.json)
  set(edits "")
  foreach(e ${ARGN})
    string(APPEND edits " '${e}'")
  endforeach()
  add_test(NAME vigil-solve.scenario-file-rejects-${name}
    COMMAND sh -c "rm -f '${out}/bad-${name}-solution.json' && ${edit} '${scenarios}/oncoming.json' '${bad}'${edits} && '${expect_failure}' --status 2 '${regex}' '${solve}' --scenario-file '${bad}' --out '${out}/bad-${name}-solution.json' && test ! -e '${out}/bad-${name}-solution.json'")
  set_tests_properties(vigil-solve.scenario-file-rejects-${name} PROPERTIES LABELS unit)
endfunction()
scenario_rejects(misspelt-field "scenario file .*: players\\[1\\]\\.terms\\[0\\]: unknown field \"wieght\"" "players.1.terms.0.weight>wieght")
scenario_rejects(negative-weight "players\\[1\\]\\.terms\\[1\\]\\.weight: must be >= 0, got -5" "players.1.terms.1.weight=-5")
scenario_rejects(game-mismatch "players: the intersection game has 3 players" "game=\"intersection\"")
scenario_rejects(zero-input-weights "players\\[0\\]\\.input_weights\\[0\\]: must be > 0 while control_regularisation is 0" "players.0.input_weights=[0,0]")
scenario_rejects(reversed-lane "players\\[0\\]\\.lane\\.points_m: the lane runs against the player.s initial heading" "players.0.lane.points_m=[[1.5,1000.0],[1.5,-1000.0]]")
scenario_rejects(lane-row-not-the-half-width "players\\[0\\]\\.constraints\\[1\\]\\.bound: a lane row.s bound \\(d_lane 2\\.5 m\\) must equal players\\[0\\]\\.lane\\.half_width_m \\(0\\.05 m\\)" "players.0.lane.half_width_m=0.05")
scenario_rejects(t-adv-beyond-horizon "rejected the game \\(bad_window\\)" "t_adv_s=16")
vigil_solve_rejects(missing-scenario-file "cannot open the file" --scenario-file /nonexistent.json --out ${out}/x.json)
vigil_solve_rejects(scenario-and-file "give one of --scenario, --scenario-file" --scenario oncoming --scenario-file ${scenarios}/oncoming.json --t-adv 0 --out ${out}/x.json)
add_test(NAME vigil-solve.scenario-file-rejects-not-json
  COMMAND sh -c "printf '{\\n \"game\": \"oncoming\",\\n}\\n' > '${out}/not-json.json' && '${expect_failure}' --status 2 'not valid JSON \\(byte [0-9]+\\): parse error at line 3, column 1' '${solve}' --scenario-file '${out}/not-json.json' --out '${out}/x.json'")
set_tests_properties(vigil-solve.scenario-file-rejects-not-json PROPERTIES LABELS unit)

# The bench tools (planner/bench/) print numbers and never run here; a bad
# command line is still exit code 2 with their usage line.
function(bench_tool_rejects tool name)
  if(NOT TARGET ${tool})
    return()
  endif()
  add_test(NAME ${tool}.rejects-${name}
    COMMAND ${expect_failure} --status 2 "usage: ${tool}" $<TARGET_FILE:${tool}> ${ARGN})
  set_tests_properties(${tool}.rejects-${name} PROPERTIES LABELS unit)
endfunction()
bench_tool_rejects(vigil-continuation zero-step --step 0)
bench_tool_rejects(vigil-continuation unknown-scenario --scenario merge)
bench_tool_rejects(vigil-continuation beyond-horizon --to 16)
bench_tool_rejects(vigil-continuation from-after-to --from 2 --to 1)
bench_tool_rejects(vigil-continuation unknown-walk --walk mu)
bench_tool_rejects(vigil-continuation zero-weight-step --walk adversarial-weight --step 0)
bench_tool_rejects(vigil-continuation t-adv-beyond-horizon --walk adversarial-weight --t-adv 16)
bench_tool_rejects(vigil-starts unknown-scenario --scenario merge)
bench_tool_rejects(vigil-starts negative-t-adv --t-adv -1)
bench_tool_rejects(vigil-starts t-adv-beyond-horizon --t-adv 16)
bench_tool_rejects(vigil-starts t-adv-without-value --t-adv)
bench_tool_rejects(vigil-robustness negative-count --cold -1)
bench_tool_rejects(vigil-robustness not-a-number --noise-m abc)
bench_tool_rejects(vigil-anytime unknown-scenario --scenario merge)
bench_tool_rejects(vigil-anytime zero-budget --budgets 5,0)
bench_tool_rejects(vigil-anytime budget-not-a-number --budgets 5,x)
bench_tool_rejects(vigil-anytime t-adv-beyond-horizon --t-adv 16)
bench_tool_rejects(vigil-robustness negative-seed --seed -1)
bench_tool_rejects(vigil-robustness seed-without-digits --seed x)

# --help is the usage on stdout and exit code 0, as for the other tools.
foreach(tool vigil-continuation vigil-starts vigil-robustness vigil-anytime)
  if(TARGET ${tool})
    add_test(NAME ${tool}.help
      COMMAND sh -c "out=$('$<TARGET_FILE:${tool}>' --help 2>/dev/null) && printf '%s\\n' \"$out\" | grep -q '^usage: ${tool}'")
    set_tests_properties(${tool}.help PROPERTIES LABELS unit)
  endif()
endforeach()
