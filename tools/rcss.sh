#!/usr/bin/env bash
# The league's real server (rcssserver3d 0.7.3, installed from ../shared/peers) for tests and
# measurements, on free loopback ports.
#   tools/rcss.sh install            installs it if missing (apt runtime packages + /opt/rcssserver3d)
#   tools/rcss.sh check              exit 0 when installed and runnable
#   tools/rcss.sh start [rcss-start options]
#                                    starts one on a free port pair, prints "AGENT_PORT MONITOR_PORT PID"
#   tools/rcss.sh stop MONITOR_PORT  stops it ((killsim), then its PID)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
prefix=/opt/rcssserver3d

peers() {  # where the packaged server is: $KSOBI_PEERS, else ../shared/peers beside the clone
  local d
  for d in "${KSOBI_PEERS:-}" "$here/../shared/peers" /work/shared/peers; do
    if [[ -n "$d" && -x "$d/install.sh" ]]; then echo "$d"; return 0; fi
  done
  return 1
}

free_port() {
  python3 - <<'PY'
import socket
s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()
PY
}

case "${1:-}" in
  install)
    if [[ -x $prefix/bin/rcss-start && -x $prefix/bin/rcssserver3d ]]; then
      echo "rcss: installed in $prefix"
      exit 0
    fi
    p=$(peers) || { echo "rcss: the packaged server (../shared/peers/install.sh) is not on this machine" >&2; exit 1; }
    "$p/install.sh"
    ;;
  check)
    [[ -x $prefix/bin/rcss-start && -x $prefix/bin/rcssserver3d ]]
    ;;
  start)
    shift
    for attempt in 1 2 3 4 5; do
      a=$(free_port); m=$(free_port)
      [[ $a == "$m" ]] && continue
      if pid=$($prefix/bin/rcss-start --agent-port "$a" --monitor-port "$m" --pidfile "/tmp/rcssserver3d-$m.pid" "$@" 2>/dev/null); then
        echo "$a $m $pid"
        exit 0
      fi
    done
    echo "rcss: could not start rcssserver3d" >&2
    exit 1
    ;;
  stop)
    $prefix/bin/rcss-stop --monitor-port "$2" --pidfile "/tmp/rcssserver3d-$2.pid" >/dev/null 2>&1 || true
    ;;
  *)
    sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
