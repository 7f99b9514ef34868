#!/usr/bin/env bash
# The paper's three computers on one machine: three network namespaces joined by a bridge.
#
#   bash scripts/three_hosts.sh up       # make sb-perception, sb-dialogue, sb-arm (10.77.0.1-3)
#   sortbot launch --config data/launch/three-hosts.toml --script lines.txt --json world.json
#   bash scripts/three_hosts.sh cut sb-perception 5     # that host's link down for 5 s
#   bash scripts/three_hosts.sh netem sb-dialogue       # 30% loss, 100 ms delay on its link
#   bash scripts/three_hosts.sh down     # remove them again (also after a failure)
#
# All traffic stays inside the namespaces: each has loopback and one veth into the bridge
# sb-br0, which lives in a fourth namespace (sb-switch), not on this machine's own network.
set -euo pipefail
HOSTS=(sb-perception sb-dialogue sb-arm)
SWITCH=sb-switch
BRIDGE=sb-br0

up() {
  down 2>/dev/null || true
  # Room for a burst of camera-frame fragments (best-effort: a lost fragment loses the frame).
  [ "$(sysctl -n net.core.rmem_max)" -ge 16777216 ] || sysctl -q -w net.core.rmem_max=16777216
  ip netns add "$SWITCH"
  ip -n "$SWITCH" link add "$BRIDGE" type bridge
  ip -n "$SWITCH" link set "$BRIDGE" up
  local i=1
  for ns in "${HOSTS[@]}"; do
    ip netns add "$ns"
    ip -n "$ns" link set lo up
    ip link add "veth$i" netns "$ns" type veth peer name "port$i" netns "$SWITCH"
    ip -n "$SWITCH" link set "port$i" master "$BRIDGE"
    ip -n "$SWITCH" link set "port$i" up
    ip -n "$ns" addr add "10.77.0.$i/24" dev "veth$i"
    ip -n "$ns" link set "veth$i" up
    i=$((i + 1))
  done
}

down() {
  for ns in "${HOSTS[@]}" "$SWITCH"; do
    ip netns del "$ns" 2>/dev/null || true
  done
}

index() {  # the veth number of a host
  local i=1
  for ns in "${HOSTS[@]}"; do
    [ "$ns" = "$1" ] && { echo "$i"; return; }
    i=$((i + 1))
  done
  echo "unknown host $1 (one of ${HOSTS[*]})" >&2
  exit 2
}

cut_link() {  # host seconds: the host's end of the link down, then up again
  local i; i="$(index "$1")"
  ip -n "$1" link set "veth$i" down
  sleep "$2"
  ip -n "$1" link set "veth$i" up
}

has_netem() {  # whether this kernel has the netem qdisc
  ip netns add sb-probe 2>/dev/null || true
  local ok=0
  ip netns exec sb-probe tc qdisc add dev lo root netem delay 1ms 2>/dev/null || ok=1
  ip netns del sb-probe
  return "$ok"
}

netem() {  # host [loss%] [delay]
  local i; i="$(index "$1")"
  ip netns exec "$1" tc qdisc replace dev "veth$i" root netem loss "${2:-30}%" delay "${3:-100ms}"
}

case "${1:-}" in
  up) up ;;
  down) down ;;
  cut) cut_link "$2" "${3:-5}" ;;
  netem) netem "$2" "${3:-30}" "${4:-100ms}" ;;
  has-netem) has_netem ;;
  *) echo "usage: $0 up|down|cut HOST SECONDS|netem HOST [LOSS%] [DELAY]" >&2; exit 2 ;;
esac
