# One folder per plugin kind, one folder per plugin; each plugin is one vn_add_plugin(). The
# libraries they share are in libs/.
#
# Every plugin here gets a vn-conform test, conform.<kind>.<name> (tests/conformance).
# What a plugin's test needs is said beside the plugin:
#   vn_conform(TARGET ARGS...)               the arguments of its test
#   vn_conform_variant(TARGET NAME ARGS...)  one more test, conform.<kind>.<NAME>
#   vn_conform_skip(TARGET REASON)           no test, and why
function(vn_conform target)
  set_property(TARGET ${target} PROPERTY VN_CONFORM_ARGS ${ARGN})
endfunction()
function(vn_conform_variant target name)
  set_property(TARGET ${target} APPEND PROPERTY VN_CONFORM_VARIANTS ${name})
  set_property(TARGET ${target} PROPERTY VN_CONFORM_VARIANT_${name} ${ARGN})
endfunction()
function(vn_conform_skip target reason)
  set_property(TARGET ${target} PROPERTY VN_CONFORM_SKIP ${reason})
endfunction()

add_subdirectory(envs)
add_subdirectory(agents)
add_subdirectory(buffers)
add_subdirectory(rewards)
