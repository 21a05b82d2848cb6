#!/usr/bin/env bash
# Runs a command in a network namespace of its own whose loopback carries multicast, so the LCM
# tests neither change the host's routes nor see other traffic. Needs root or CAP_SYS_ADMIN,
# as `make test` has; without them it fails loudly (a test that cannot run is not a pass).
set -euo pipefail
if [[ "${1:-}" != "--inside" ]]; then
  if ! unshare --net -- true 2>/dev/null; then
    echo "in_private_netns: cannot create a network namespace (run the tests as root)" >&2
    exit 1
  fi
  exec unshare --net -- "$0" --inside "$@"
fi
shift
ip link set lo up
ip link set lo multicast on
ip route add 224.0.0.0/4 dev lo
exec "$@"
