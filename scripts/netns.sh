# Test hosts in network namespaces (comm.md §2.2), sourced by the swarm end-to-end test and the
# LCM benchmark. Needs root. Hosts $1-h1 … $1-hN each have eth0 (10.77.0.i/24, multicast routed
# to it) on a veth whose other end, vhI, is a port of bridge br0 in $1-br; br1 there takes the
# ports of a split. IGMP snooping is off, so delivery does not depend on IGMP reports.

# netns_make PREFIX HOSTS
netns_make() {
  local prefix=$1 hosts=$2 h
  ip netns add "$prefix-br" || return 1
  ip -n "$prefix-br" link set lo up
  for b in br0 br1; do
    ip -n "$prefix-br" link add $b type bridge mcast_snooping 0 stp_state 0
    ip -n "$prefix-br" link set $b up
  done
  for h in $(seq 1 "$hosts"); do
    ip netns add "$prefix-h$h"
    ip -n "$prefix-h$h" link set lo up
    ip -n "$prefix-h$h" link add eth0 type veth peer name vh$h
    ip -n "$prefix-h$h" link set vh$h netns "$prefix-br"
    ip -n "$prefix-br" link set vh$h master br0 up
    ip -n "$prefix-h$h" addr add 10.77.0.$h/24 dev eth0
    ip -n "$prefix-h$h" link set eth0 up
    ip -n "$prefix-h$h" route add 224.0.0.0/4 dev eth0
  done
}

# netns_loss PREFIX PERCENT: drops that share of the frames the bridge forwards, both ways
# (this kernel has no netem). PERCENT 0 removes the rule.
netns_loss() {
  local prefix=$1 percent=$2
  ip netns exec "$prefix-br" nft delete table bridge loss 2>/dev/null || true
  [[ $percent == 0 ]] && return 0
  ip netns exec "$prefix-br" nft add table bridge loss
  ip netns exec "$prefix-br" nft add chain bridge loss c '{ type filter hook forward priority 0; }'
  ip netns exec "$prefix-br" nft add rule bridge loss c numgen random mod 1000 '<' \
    "$(awk -v p="$percent" 'BEGIN { printf "%d", p * 10 }')" drop
}

# netns_remove PREFIX HOSTS
netns_remove() {
  local prefix=$1 hosts=$2 h
  for h in $(seq 1 "$hosts"); do ip netns del "$prefix-h$h" 2>/dev/null || true; done
  ip netns del "$prefix-br" 2>/dev/null || true
}
