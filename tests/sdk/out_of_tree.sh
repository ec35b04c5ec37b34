#!/usr/bin/env bash
# The SDK promise, end to end: install VizNav into a fresh prefix, build the example plugin
# outside the tree with only find_package(VizNav), check it with the installed vn-conform,
# and use it in a run of the installed vnhost. Nothing of the host is rebuilt.
#   out_of_tree.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$source/examples/upright_bonus" -B "$work/plugin" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/plugin" >/dev/null
plugin="$work/plugin/reward_upright_bonus.so"
test -f "$plugin"

"$work/prefix/bin/vn-conform" "$plugin"

cat > "$work/experiment.yaml" <<YAML
plugin_path: [plugin]
run: {name: upright, episodes: 5, max_steps: 200, learn_start: 100000}
env: {plugin: pendulum}
agent: {plugin: random}
buffer: {plugin: er}
rewards:
  - {plugin: env_reward}
  - {plugin: upright_bonus, weight: 0.5, params: {angle: 0.5}}
YAML
"$work/prefix/bin/vnhost" run "$work/experiment.yaml" --out "$work/run"

# The installed vnhost found the shipped plugins beside itself and the new one on the
# config's plugin_path; the new term has its column, and each return is the weighted sum.
header=$(head -1 "$work/run/episodes.csv")
[ "$header" = "episode,steps,return,discounted_return,success,collided,epsilon,wall_time_s,r_env_reward,r_upright_bonus" ] \
  || { echo "unexpected header: $header"; exit 1; }
awk -F, 'NR > 1 {
  if ($10 < 0 || $10 > 200 || $10 != int($10)) { print "bonus sum " $10 " is not a count of steps"; exit 1 }
  d = $3 - ($9 + 0.5 * $10); if (d < -1e-3 || d > 1e-3) { print "return " $3 " != env_reward + 0.5 bonus"; exit 1 }
  n++ } END { if (n != 5) { print n " episodes"; exit 1 } }' "$work/run/episodes.csv"
grep -q "upright_bonus" <("$work/prefix/bin/vnhost" plugins --plugin-path "$work/plugin")
echo "out-of-tree plugin built, conformant and used by the installed vnhost"
