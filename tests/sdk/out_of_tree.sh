#!/usr/bin/env bash
# The SDK promise, end to end, by the steps of docs/writing-a-plugin.md: install VizNav into
# a fresh prefix, copy the installed example plugin, build it outside the tree with only
# find_package(VizNav) and no build type, check it with the installed vn-conform, use it in
# a run of the installed vnhost, and install it where that vnhost finds it by name.
# Nothing of the host is rebuilt.
#   out_of_tree.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" >/dev/null
cp -r "$prefix/share/viznav/examples/upright_bonus" "$work/my_plugin"
cd "$work/my_plugin"
cmake -S . -B build -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
compile=$(cmake --build build --verbose)
plugin="$work/my_plugin/build/reward_upright_bonus.so"
test -f "$plugin"

# No build type given: vn_add_plugin chose Release, so the plugin is optimised as vnhost is.
grep -q '^CMAKE_BUILD_TYPE:STRING=Release$' build/CMakeCache.txt \
  || { echo "the plugin project's build type is not Release"; exit 1; }
grep -q -- ' -O3 ' <<<"$compile" || { echo "the plugin was not compiled with -O3: $compile"; exit 1; }

"$prefix/bin/vn-conform" build/reward_upright_bonus.so

cat > "$work/experiment.yaml" <<YAML
plugin_path: [my_plugin/build]
run: {name: upright, episodes: 5, max_steps: 200, learn_start: 100000}
env: {plugin: pendulum}
agent: {plugin: random}
buffer: {plugin: er}
rewards:
  - {plugin: env_reward}
  - {plugin: upright_bonus, weight: 0.5, params: {angle: 0.5}}
YAML
"$prefix/bin/vnhost" run "$work/experiment.yaml" --out "$work/run"

# The installed vnhost found the shipped plugins beside itself and the new one on the
# config's plugin_path; the new term has its column, and each return is the weighted sum.
header=$(head -1 "$work/run/episodes.csv")
[ "$header" = "episode,steps,return,discounted_return,success,collided,epsilon,wall_time_s,world_seed,r_env_reward,r_upright_bonus" ] \
  || { echo "unexpected header: $header"; exit 1; }
awk -F, 'NR > 1 {
  if ($11 < 0 || $11 > 200 || $11 != int($11)) { print "bonus sum " $11 " is not a count of steps"; exit 1 }
  d = $3 - ($10 + 0.5 * $11); if (d < -1e-3 || d > 1e-3) { print "return " $3 " != env_reward + 0.5 bonus"; exit 1 }
  n++ } END { if (n != 5) { print n " episodes"; exit 1 } }' "$work/run/episodes.csv"
grep -q "upright_bonus" <("$prefix/bin/vnhost" plugins --plugin-path "$work/my_plugin/build")

# Installed with no prefix given, it lands beside the shipped plugins, and the installed
# vnhost knows it by name with no plugin path at all.
cmake --install build >/dev/null
test -f "$prefix/lib/viznav/plugins/reward_upright_bonus.so" \
  || { echo "cmake --install put the plugin elsewhere than $prefix/lib/viznav/plugins"; exit 1; }
shown=$(cd / && "$prefix/bin/vnhost" plugins show upright_bonus)
grep -q "reads the signals: theta" <<<"$shown" || { echo "plugins show upright_bonus: $shown"; exit 1; }

# The installed Python module (when the build has it) finds the shipped plugins beside
# itself and the new one where it was installed, and composes the two terms as vnhost does.
site=$(ls -d "$prefix"/lib/python3*/dist-packages 2>/dev/null | head -1 || true)
if [ -n "$site" ]; then
  test -f "$site/viznav/__init__.py" || { echo "cmake --install put no viznav package in $site"; exit 1; }
  (cd / && PYTHONPATH="$site" /usr/bin/python3 - <<'PY'
import math, viznav
env = viznav.make("pendulum", rewards=[{"plugin": "env_reward"},
                                       {"plugin": "upright_bonus", "weight": 0.5, "params": {"angle": 0.5}}])
assert viznav.__file__.startswith(__import__("sys").path[0]), viznav.__file__
env.reset(seed=1)
_, r, _, _, info = env.step([0.0])
assert r == info["r_env_reward"] + 0.5 * info["r_upright_bonus"], (r, info)
PY
  ) || { echo "the installed viznav module failed"; exit 1; }
fi
echo "out-of-tree plugin built, conformant, used and installed for the installed vnhost (and from Python)"
