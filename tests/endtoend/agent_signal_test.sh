#!/usr/bin/env bash
# `bdpgo agent` on SIGTERM writes its state and exits 0; with a robot of its swarm it holds the
# keyframes its front end gave it. Run inside a private network namespace (in_private_netns.sh).
#   agent_signal_test.sh BDPGO
set -euo pipefail
BDPGO=$(realpath "$1")
WORK=$(mktemp -d /tmp/bdpgo_agent_signal.XXXXXX)
trap 'kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$WORK"' EXIT
cd "$WORK"
fail() { echo "agent_signal_test: FAIL: $*" >&2; cat agent.log >&2 || true; exit 1; }
URL='udpm://239.255.76.67:7951?ttl=0'
"$BDPGO" generate manhattan2d -o world.g2o --poses 60 --seed 2 >/dev/null
"$BDPGO" agent --id 1 --robots 2 --dimension 2 --url "$URL" --out out --idle-exit 0 \
  > agent.log 2>&1 &
agent=$!
"$BDPGO" replay world.g2o --robot 1 --robots 2 --url "$URL" --speed 50 --agent-timeout 10 \
  > replay.log 2>&1 || fail "the replay did not end: $(cat replay.log)"
grep -q "NO --swarm-key" agent.log || fail "no warning about the open swarm"
kill -TERM $agent
wait $agent || fail "the agent exited with $? on SIGTERM"
for f in report.json graph.g2o partition.csv; do [[ -s out/$f ]] || fail "no out/$f"; done
grep -q '"exit_reason": "signal"' out/report.json || fail "exit_reason is not signal"
grep -q '"front_end_done": true' out/report.json || fail "the front end's end was not taken"
made=$(grep -c '^VERTEX_SE2' out/graph.g2o)
held=$(awk -F'[:,]' '/"keyframes":/ { gsub(/ /, "", $2); print $2; exit }' out/report.json)
[[ $made -gt 0 && $made -eq $held ]] || fail "graph.g2o has $made vertices, the report $held"
[[ $(wc -l < out/partition.csv) -eq $((held + 1)) ]] || fail "partition.csv has not one row per keyframe"
echo "agent_signal_test: passed ($held keyframes written on SIGTERM)"
