#!/usr/bin/env bash
# The swarm end-to-end test: five `bdpgo agent` processes, each in its own network namespace,
# joined by a bridge in a sixth (docs/net_lcm.md, comm.md §3), each fed by its `bdpgo replay`.
# While the robots explore, in turn: robot 2's link is cut and restored; the swarm splits into
# {0,1} | {2,3,4} and merges again; 5 % random loss starts on every port (nftables: this kernel
# has no netem); robot 4's agent is killed with SIGKILL; an intruder without the key forges and
# replays packets. swarm_e2e_check then checks the survivors' reports.
#   swarm_netns_test.sh BDPGO INTRUDER CHECKER [WORK_DIR]
# Needs root; fails loudly (never passes) when namespaces cannot be made. Always cleans up.
set -euo pipefail
source "$(dirname "$(realpath "$0")")/../../scripts/netns.sh"

BDPGO=$(realpath "$1") INTRUDER=$(realpath "$2") CHECKER=$(realpath "$3")
WORK=${4:-$(mktemp -d /tmp/bdpgo_swarm_e2e.XXXXXX)}
ROBOTS=5 KILLED=4 SPEED=1 SOLVE_PERIOD=5
NS=bdpgo$$                                  # namespaces of this run only
PORT=$((7700 + $$ % 200))
URL="udpm://239.255.76.67:${PORT}?ttl=1&recv_buf_size=4194304"
pids=()

say() { awk -v t0="${T0:-0}" -v t="$(date +%s.%N)" -v m="$*" 'BEGIN { printf "[%6.2f s] %s\n", t - t0, m }'; }
now() { date +%s.%N; }
fail() { echo "swarm_netns_test: FAIL: $*" >&2; exit 1; }

cleanup() {
  for pid in "${pids[@]}"; do kill -9 "$pid" 2>/dev/null || true; done
  netns_remove "$NS" 6
}
trap cleanup EXIT

[[ $(id -u) -eq 0 ]] || fail "needs root to make network namespaces (make test runs as root)"
command -v ip >/dev/null || fail "no ip (iproute2)"
command -v nft >/dev/null || fail "no nft (nftables)"
mkdir -p "$WORK" && cd "$WORK"
echo "swarm_netns_test: work in $WORK, LCM on $URL"

# --- The network: six hosts (five robots and the intruder) on a bridge. ---
netns_make "$NS" 6 || fail "ip netns add failed: network namespaces are not available here"
host_of() { echo "$NS-h$(($1 + 1))"; }        # robot r lives in host r+1
port_of() { echo "vh$(($1 + 1))"; }

# --- The data: a 600-pose Manhattan world explored by 5 robots over 42 s. ---
"$BDPGO" generate manhattan2d -o world.g2o --poses 600 --seed 3 >/dev/null
"$BDPGO" scenario world.g2o -o world.scenario --robots $ROBOTS --rate 5 --length-ratio 4 >/dev/null
head -c 32 /dev/urandom > swarm.key

T0=$(now)
for r in $(seq 0 $((ROBOTS - 1))); do
  ip netns exec "$(host_of $r)" "$BDPGO" agent --id $r --robots $ROBOTS --dimension 2 --url "$URL" \
    --swarm-key swarm.key --out out/r$r --solve-period $SOLVE_PERIOD > agent$r.log 2>&1 &
  pids+=($!); agent_pid[$r]=$!
done
sleep 0.5
for r in $(seq 0 $((ROBOTS - 1))); do
  ip netns exec "$(host_of $r)" "$BDPGO" replay world.scenario --robot $r --robots $ROBOTS \
    --url "$URL" --swarm-key swarm.key --speed $SPEED > replay$r.log 2>&1 &
  pids+=($!); replay_pid[$r]=$!
done
say "5 agents and their replays started"

sleep 6;  ip -n "$NS-br" link set "$(port_of 2)" down; say "cut robot 2"
sleep 4;  ip -n "$NS-br" link set "$(port_of 2)" up; restore=$(now); say "restored robot 2"
sleep 4
for r in 2 3 4; do ip -n "$NS-br" link set "$(port_of $r)" master br1; done; say "split {0,1} | {2,3,4}"
sleep 6
for r in 2 3 4; do ip -n "$NS-br" link set "$(port_of $r)" master br0; done; merge=$(now); say "merged"
sleep 4
netns_loss "$NS" 5
say "5 % random loss on every port"
sleep 3
cp out/r$KILLED/report.json killed_before.json   # what robot 4 held, ≤ 1 s old
sleep 1.5
kill -9 "${agent_pid[$KILLED]}" "${replay_pid[$KILLED]}"; say "killed robot $KILLED"
sleep 2
ip netns exec "$NS-h6" "$INTRUDER" "$URL" $ROBOTS 2 intruder.json > intruder.log 2>&1 \
  || fail "the intruder did not run: $(cat intruder.log)"
say "intruder done: $(cat intruder.log)"

# --- The survivors exit by themselves once the swarm is idle. ---
for r in $(seq 0 $((ROBOTS - 1))); do
  [[ $r -eq $KILLED ]] && continue
  for _ in $(seq 1 1200); do kill -0 "${agent_pid[$r]}" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "${agent_pid[$r]}" 2>/dev/null; then
    echo "robot $r still runs 120 s later; its log ends:"; tail -5 agent$r.log
    kill -TERM "${agent_pid[$r]}"; sleep 1
  fi
done
say "survivors done"
for r in $(seq 0 $((ROBOTS - 1))); do grep -h "exits\|error" agent$r.log | tail -2 || true; done

cat > events.json <<JSON
{"robots": $ROBOTS, "killed": $KILLED, "killed_before": "killed_before.json",
 "restore_unix": $restore, "merge_unix": $merge, "solve_period": $SOLVE_PERIOD,
 "intruder": $(cat intruder.json)}
JSON
"$CHECKER" world.scenario out events.json
