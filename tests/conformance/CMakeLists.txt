# vn-conform against every shipped plugin (the first test of each), and against plugins
# broken on purpose, each of which must fail the check that names its fault.

# Every shipped plugin, with the arguments and variants declared beside it
# (vn_conform and friends, plugins/CMakeLists.txt).
foreach(target ${VN_SHIPPED_PLUGINS})
  string(REGEX REPLACE "^vn_([a-z]+)_(.+)$" "\\1;\\2" kind_name ${target})
  list(GET kind_name 0 kind)
  list(GET kind_name 1 name)
  get_target_property(skip ${target} VN_CONFORM_SKIP)
  if(skip)
    message(STATUS "vn-conform: no test for ${kind} ${name}: ${skip}")
    continue()
  endif()
  get_target_property(args ${target} VN_CONFORM_ARGS)
  if(NOT args)
    set(args "")
  endif()
  add_test(NAME conform.${kind}.${name} COMMAND vn-conform $<TARGET_FILE:${target}> ${args})
  get_target_property(variants ${target} VN_CONFORM_VARIANTS)
  if(variants)
    foreach(variant ${variants})
      get_target_property(variant_args ${target} VN_CONFORM_VARIANT_${variant})
      add_test(NAME conform.${kind}.${variant} COMMAND vn-conform $<TARGET_FILE:${target}> ${variant_args})
    endforeach()
  endif()
endforeach()

# vn_conform_must_fail(KIND NAME CHECK): vn-conform on a broken plugin must report CHECK failed.
function(vn_conform_must_fail kind name check)
  add_test(NAME conform_catches.${kind}.${name}
           COMMAND vn-conform ${VN_BROKEN_FIXTURE_DIR}/${kind}_${name}.so)
  set_tests_properties(conform_catches.${kind}.${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "\\[  FAILED  \\] ${check} "
    FAIL_REGULAR_EXPRESSION "PASSED  \\].*tests?\\.\n*$")
endfunction()

# vn_conform_must_say(TEST KIND NAME CHECK MESSAGE ARGS...): the same with vn-conform's ARGS,
# and the failure must say MESSAGE (a regular expression): which path of the check caught
# it, or which flag would let it skip.
function(vn_conform_must_say test kind name check message)
  add_test(NAME conform_catches.${kind}.${test}
           COMMAND vn-conform ${VN_BROKEN_FIXTURE_DIR}/${kind}_${name}.so ${ARGN})
  set_tests_properties(conform_catches.${kind}.${test} PROPERTIES
    PASS_REGULAR_EXPRESSION "${message}.*\\[  FAILED  \\] ${check} "
    FAIL_REGULAR_EXPRESSION "PASSED  \\].*tests?\\.\n*$")
endfunction()

vn_conform_must_fail(env ignores_seed Env.TheSameSeedGivesTheSameEpisode)
vn_conform_must_fail(env returns_nan Env.ResetAndStepWriteWhatTheSpecsDeclare)
vn_conform_must_say(world_keeps_history env world_keeps_history Env.AWorldIsItsSeedsAlone
  "world 101 after world 102 gives other observations at step 0: a world must be its seed's alone" --never-terminates)
vn_conform_must_say(sticky_terminated env sticky_terminated Env.ResetAndStepOverwriteEveryField
  "after reset, `terminated` is true when the EnvStep handed in had it set, false when not")
vn_conform_must_say(unwritten_feature env unwritten_feature Env.ResetAndStepOverwriteEveryField
  "after reset, feature 'v' is nan when the EnvStep handed in held NaN, 0 when it held 0")
# A check that cannot run fails, naming the flag that lets it skip; given the steps it
# needs, it finds the fault.
vn_conform_must_say(steps_past_the_end env steps_past_the_end Env.SteppingATerminatedEpisodeIsAnError
  "no random episode of 20 terminated within --max-steps 50.*pass --never-terminates")
vn_conform_must_say(steps_past_the_end_longer env steps_past_the_end Env.SteppingATerminatedEpisodeIsAnError
  "a step after termination must throw vn::Error" --max-steps 250)
vn_conform_must_fail(buffer wrong_transition Buffer.SampledTransitionsEqualWhatWasAdded)
vn_conform_must_fail(agent out_of_bounds Agent.ActionsAreFiniteAndWithinBounds)
vn_conform_must_fail(agent flips_sign Agent.DeterministicPolicy)
vn_conform_must_say(episode_keeps_history agent episode_keeps_history Agent.AnEpisodeIsItsSeedsAlone
  "after an episode of seed 8: an episode.s state must come from its seed alone")
vn_conform_must_say(saturated_noise agent saturated_noise Agent.DeterministicPolicy
  "the all-zero observation gave")
vn_conform_must_fail(reward undeclared_signal Reward.ReadsOnlyTheSignalsItDeclared)
vn_conform_must_say(nan_for_negative reward nan_for_negative Reward.FiniteForFiniteSignals
  "reward nan for theta = -")
vn_conform_must_say(nan_for_negative_on_pendulum reward nan_for_negative Reward.FiniteForFiniteSignals
  "reward nan for the signals of pendulum's episode 1" --env pendulum)

add_test(NAME conform_catches.abi_mismatch COMMAND vn-conform ${VN_FIXTURE_DIR}/agent_abi_mismatch.so)
set_tests_properties(conform_catches.abi_mismatch PROPERTIES
  PASS_REGULAR_EXPRESSION "built against plugin API 999.*rebuild the plugin against plugin API")

# --fixed-policy skips the checks of learning only: a scripted policy that alternates its
# output or adds noise still fails (it once passed).
vn_conform_must_say(flips_sign_fixed_policy agent flips_sign Agent.DeterministicPolicy
  "the policy must be a function of the observation alone" --fixed-policy)
vn_conform_must_say(saturated_noise_fixed_policy agent saturated_noise Agent.DeterministicPolicy
  "the all-zero observation gave" --fixed-policy)
