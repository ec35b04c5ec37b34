# vn-conform against every shipped plugin (the first test of each), and against plugins
# broken on purpose, each of which must fail the check that names its fault.

# vn_conform_test(KIND NAME [AS TEST_NAME] [ARGS...]): vn-conform on a shipped plugin must pass.
function(vn_conform_test kind name)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "AS" "")
  if(NOT arg_AS)
    set(arg_AS ${name})
  endif()
  add_test(NAME conform.${kind}.${arg_AS}
           COMMAND vn-conform $<TARGET_FILE:vn_${kind}_${name}> ${arg_UNPARSED_ARGUMENTS})
endfunction()

vn_conform_test(env pendulum)
vn_conform_test(buffer er)
vn_conform_test(buffer per)
vn_conform_test(reward env_reward)
vn_conform_test(reward collision)
vn_conform_test(reward distance)
vn_conform_test(reward orientation)
vn_conform_test(reward time_step)
vn_conform_test(reward progress)
# The start is fixed unless start_jitter > 0: checked both ways.
vn_conform_test(env neighborhood --deterministic)
vn_conform_test(env neighborhood AS neighborhood_jitter --set start_jitter=2)
# The city's traffic varies with the episode seed unless vary_traffic=false: checked both ways.
vn_conform_test(env city)
vn_conform_test(env city AS city_fixed_traffic --set vary_traffic=false --deterministic)
# The learning agents on synthetic features, and on the drone world's images (64x64 RGB and
# depth through the paper's conv streams).
foreach(agent td3 ddpg)
  vn_conform_test(agent ${agent})
  vn_conform_test(agent ${agent} AS ${agent}_images --env neighborhood)
  vn_conform_test(agent ${agent} AS ${agent}_shared_encoder --env neighborhood --set encoder=shared)
endforeach()
# Not a learning agent: its policy draws afresh each call and learn() does nothing.
vn_conform_test(agent random --gtest_filter=-Agent.Deterministic*:Agent.Learn*:Agent.MovesToward*:Agent.Sends*)

# vn_conform_must_fail(KIND NAME CHECK): vn-conform on a broken plugin must report CHECK failed.
function(vn_conform_must_fail kind name check)
  add_test(NAME conform_catches.${kind}.${name}
           COMMAND vn-conform ${VN_BROKEN_FIXTURE_DIR}/${kind}_${name}.so)
  set_tests_properties(conform_catches.${kind}.${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "\\[  FAILED  \\] ${check} "
    FAIL_REGULAR_EXPRESSION "PASSED  \\].*tests?\\.\n*$")
endfunction()

vn_conform_must_fail(env ignores_seed Env.TheSameSeedGivesTheSameEpisode)
vn_conform_must_fail(env returns_nan Env.ResetAndStepWriteWhatTheSpecsDeclare)
vn_conform_must_fail(buffer wrong_transition Buffer.SampledTransitionsEqualWhatWasAdded)
vn_conform_must_fail(agent out_of_bounds Agent.ActionsAreFiniteAndWithinBounds)
vn_conform_must_fail(reward undeclared_signal Reward.ReadsOnlyTheSignalsItDeclared)

add_test(NAME conform_catches.abi_mismatch COMMAND vn-conform ${VN_FIXTURE_DIR}/agent_abi_mismatch.so)
set_tests_properties(conform_catches.abi_mismatch PROPERTIES
  PASS_REGULAR_EXPRESSION "built against plugin API 999.*rebuild the plugin against plugin API")
