# Process bookkeeping for launch scripts and integration tests (source it). Every process is
# started through lg_start and stopped by its PID, never by name; an EXIT trap stops whatever
# is still running, so an aborted script leaves nothing behind.
#   lg_start NAME CMD...   start in the background, output to $LG_LOG_DIR/NAME.log; sets LG_LAST_PID
#   lg_stop NAME           SIGTERM, wait up to LG_STOP_TIMEOUT_S (default 2) s, then SIGKILL; returns its exit code
#   lg_stop_all            stop every process still running, last started first
#   lg_wait NAME [S]       wait for a process to end by itself (timeout S, default 600); returns its exit code

LG_LOG_DIR_OWNED=0
if [ -z "${LG_LOG_DIR:-}" ]; then
  LG_LOG_DIR="$(mktemp -d -t leanguard.XXXXXX)"
  LG_LOG_DIR_OWNED=1   # a folder of our own: removed by lg_cleanup_logs when all went well
fi
mkdir -p "$LG_LOG_DIR"
declare -gA LG_PID=()
declare -ga LG_ORDER=()
declare -gA LG_STOP_MS=()
LG_LAST_PID=""
# Waiting loops use builtins only (kill -0, read -t, EPOCHREALTIME): a fork and exec of sleep or
# date per poll cost milliseconds of CPU on these VMs, and polling every 20 ms that way was
# visible in the latency benchmark's p99 (docs/latency.md). read -t on a pipe that only this
# shell holds open is a sleep without a process.
exec {LG_PAUSE_FD}<> <(:)
lg_pause() { read -r -t "$1" -u "$LG_PAUSE_FD" || true; }

lg_start() {
  local name="$1"
  shift
  "$@" > "$LG_LOG_DIR/$name.log" 2>&1 {LG_PAUSE_FD}<&- &   # the pause pipe stays ours
  LG_LAST_PID=$!
  LG_PID[$name]=$LG_LAST_PID
  LG_ORDER+=("$name")
}

lg_running() { kill -0 "${LG_PID[$1]}" 2>/dev/null; }

lg_now_us() { LG_NOW_US=${EPOCHREALTIME/[.,]/}; }   # no subshell: sets LG_NOW_US
lg_now_ms() { lg_now_us; echo $(( LG_NOW_US / 1000 )); }

lg_stop() {
  local name="$1" pid="${LG_PID[$1]:-}" rc=0
  [ -n "$pid" ] || return 0
  lg_now_us
  local start=$LG_NOW_US
  kill -TERM "$pid" 2>/dev/null || true
  local deadline=$(( start + ${LG_STOP_TIMEOUT_S:-2} * 1000000 ))
  while kill -0 "$pid" 2>/dev/null && lg_now_us && [ "$LG_NOW_US" -lt "$deadline" ]; do lg_pause 0.01; done
  if kill -0 "$pid" 2>/dev/null; then
    echo "lg_stop: $name (pid $pid) ignored SIGTERM for ${LG_STOP_TIMEOUT_S:-2} s; killing it" >&2
    kill -KILL "$pid" 2>/dev/null || true
  fi
  wait "$pid" 2>/dev/null || rc=$?
  lg_now_us
  LG_STOP_MS[$name]=$(( (LG_NOW_US - start) / 1000 ))
  unset "LG_PID[$name]"
  return $rc
}

lg_wait() {
  local name="$1" timeout_s="${2:-600}" pid="${LG_PID[$1]}" rc=0
  lg_now_us
  local deadline=$(( LG_NOW_US + timeout_s * 1000000 ))
  while kill -0 "$pid" 2>/dev/null && lg_now_us && [ "$LG_NOW_US" -lt "$deadline" ]; do lg_pause 0.05; done
  if kill -0 "$pid" 2>/dev/null; then
    echo "lg_wait: $name (pid $pid) still running after $timeout_s s" >&2
    lg_stop "$name" || true
    return 124
  fi
  wait "$pid" 2>/dev/null || rc=$?
  unset "LG_PID[$name]"
  return $rc
}

lg_stop_all() {
  local i status=0
  for (( i=${#LG_ORDER[@]}-1; i>=0; i-- )); do
    local name="${LG_ORDER[$i]}"
    [ -n "${LG_PID[$name]:-}" ] || continue
    lg_stop "$name" || status=$?
  done
  return $status
}

lg_log() { cat "$LG_LOG_DIR/$1.log"; }

# Removes the log folder if this script created it (kept when LG_KEEP_LOGS is set).
lg_cleanup_logs() {
  [ "$LG_LOG_DIR_OWNED" = 1 ] && [ -z "${LG_KEEP_LOGS:-}" ] && rm -rf "$LG_LOG_DIR"
  return 0
}

trap 'lg_stop_all >/dev/null 2>&1 || true' EXIT
