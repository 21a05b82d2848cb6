#!/usr/bin/env bash
# LCM transfer times through bdpgo's link between two network namespaces on a bridge, at 0, 1
# and 5 % random frame loss both ways (nftables), for 1 KB, 100 KB and 2 MB messages (the last is
# a state sync: 1539 chunks). Writes docs/results/lcm_transport.csv. Needs root.
#   bench/lcm_transport.sh [BDPGO] [MESSAGES]
set -euo pipefail
ROOT=$(dirname "$(realpath "$0")")/..
source "$ROOT/scripts/netns.sh"
BDPGO=$(realpath "${1:-$ROOT/build/release/apps/bdpgo/bdpgo}")
MESSAGES=${2:-20}
NS=bdpgob$$
URL="udpm://239.255.76.67:7799?ttl=1&recv_buf_size=4194304"
OUT=$ROOT/docs/results/lcm_transport.csv
trap 'netns_remove "$NS" 2' EXIT
netns_make "$NS" 2 || { echo "lcm_transport: cannot make network namespaces (root?)" >&2; exit 1; }
echo "loss_percent,bytes,sent,received,p50_ms,p90_ms,max_ms,nacks_sent" > "$OUT"
for loss in 0 1 5; do
  netns_loss "$NS" "$loss"
  ip netns exec "$NS-h2" "$BDPGO" bench lcm --role receive --url "$URL" --messages "$MESSAGES" \
    --csv "$OUT" --label "$loss" &
  receiver=$!
  sleep 0.3
  ip netns exec "$NS-h1" "$BDPGO" bench lcm --role send --url "$URL" --messages "$MESSAGES" >/dev/null
  wait $receiver
done
column -s, -t < "$OUT"
echo "written to $OUT ($(nproc) cores, $(uname -r))"
