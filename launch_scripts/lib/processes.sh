# Process bookkeeping for launch scripts and integration tests (source it). Every process is
# started through lg_start and stopped by its PID, never by name; an EXIT trap stops whatever
# is still running, so an aborted script leaves nothing behind.
#   lg_start NAME CMD...   start in the background, output to $LG_LOG_DIR/NAME.log; sets LG_LAST_PID
#   lg_stop NAME           SIGTERM, wait up to LG_STOP_TIMEOUT_S (default 2) s, then SIGKILL; returns its exit code
#   lg_stop_all            stop every process still running, last started first
#   lg_wait NAME [S]       wait for a process to end by itself (timeout S, default 600); returns its exit code
#   lg_watch NAME [S]      lg_wait, and meanwhile watch every other process started here: the first
#                          to end is reported at once on stderr and lg_watch returns 3 (LG_ENDED names it)
#   lg_exit_text RC        "exit 3", or "killed by SIGKILL (exit 137)"
#   lg_clean_shm DOMAIN    remove the Fast DDS shared-memory files that killed processes left

LG_LOG_DIR_OWNED=0
if [ -z "${LG_LOG_DIR:-}" ]; then
  LG_LOG_DIR="$(mktemp -d -t leanguard.XXXXXX)"
  LG_LOG_DIR_OWNED=1   # a folder of our own: removed by lg_cleanup_logs when all went well
fi
mkdir -p "$LG_LOG_DIR"
declare -gA LG_PID=()
declare -ga LG_ORDER=()
declare -gA LG_STOP_MS=()
# Processes found ended before lg_stop (by lg_watch, or by lg_stop itself): NAME -> exit code.
declare -gA LG_ENDED_RC=()
LG_ENDED=""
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
  if [ -z "$pid" ]; then
    LG_STOP_MS[$name]=0
    return "${LG_ENDED_RC[$name]:-0}"
  fi
  lg_now_us
  local start=$LG_NOW_US
  if ! kill -0 "$pid" 2>/dev/null; then   # ended already: its own exit code, no SIGTERM sent
    LG_STOP_MS[$name]=0
    lg_reap "$name" || rc=$?
    return $rc
  fi
  kill -TERM "$pid" 2>/dev/null || true
  local deadline=$(( start + ${LG_STOP_TIMEOUT_S:-2} * 1000000 ))
  while kill -0 "$pid" 2>/dev/null && lg_now_us && [ "$LG_NOW_US" -lt "$deadline" ]; do lg_pause 0.01; done
  if kill -0 "$pid" 2>/dev/null; then
    echo "lg_stop: $name (pid $pid) ignored SIGTERM for ${LG_STOP_TIMEOUT_S:-2} s; killing it" >&2
    # Where it was stuck, for the one who reads the logs: every thread's stack (gdb, at most 20 s).
    if command -v gdb > /dev/null && [ -n "${LG_LOG_DIR:-}" ]; then
      timeout 20 gdb -p "$pid" -batch -ex "thread apply all bt" > "$LG_LOG_DIR/$name.stacks" 2>&1 &&
        echo "lg_stop: $name's thread stacks in $LG_LOG_DIR/$name.stacks" >&2
    fi
    kill -KILL "$pid" 2>/dev/null || true
  fi
  wait "$pid" 2>/dev/null || rc=$?
  lg_now_us
  LG_STOP_MS[$name]=$(( (LG_NOW_US - start) / 1000 ))
  unset "LG_PID[$name]"
  return $rc
}

# lg_reap NAME: a process that has ended: its exit code (returned, and kept in LG_ENDED_RC), and
# it is forgotten.
lg_reap() {
  local rc=0
  wait "${LG_PID[$1]}" 2>/dev/null || rc=$?
  LG_ENDED_RC[$1]=$rc
  unset "LG_PID[$1]"
  return $rc
}

lg_wait() { lg_wait_watching "$1" "${2:-600}" 0; }

lg_exit_text() {
  local rc="$1"
  if [ "$rc" -gt 128 ] && [ "$rc" -lt 160 ]; then
    echo "killed by SIG$(kill -l $(( rc - 128 )) 2>/dev/null || echo $(( rc - 128 ))) (exit $rc)"
  else
    echo "exit $rc"
  fi
}

lg_watch() { lg_wait_watching "$1" "${2:-600}" 1; }

# lg_wait_watching NAME TIMEOUT_S WATCH: lg_wait (WATCH 0) and lg_watch (WATCH 1).
lg_wait_watching() {
  local name="$1" timeout_s="$2" watch="$3" pid="${LG_PID[$1]}" rc=0 other
  lg_now_us
  local deadline=$(( LG_NOW_US + timeout_s * 1000000 ))
  LG_ENDED=""
  while kill -0 "$pid" 2>/dev/null && lg_now_us && [ "$LG_NOW_US" -lt "$deadline" ]; do
    if [ "$watch" = 1 ]; then
      for other in "${!LG_PID[@]}"; do
        [ "$other" = "$name" ] && continue
        kill -0 "${LG_PID[$other]}" 2>/dev/null && continue
        local other_pid="${LG_PID[$other]}"
        rc=0
        lg_reap "$other" || rc=$?
        echo "$other (pid $other_pid) ended during the run: $(lg_exit_text "$rc")" >&2
        LG_ENDED="$other"
        return 3
      done
    fi
    lg_pause 0.05
  done
  if kill -0 "$pid" 2>/dev/null; then
    echo "lg_wait: $name (pid $pid) still running after $timeout_s s" >&2
    lg_stop "$name" || true
    return 124
  fi
  wait "$pid" 2>/dev/null || rc=$?
  unset "LG_PID[$name]"
  return $rc
}

# Fast DDS shared memory (/dev/shm) after a SIGKILL or a crash: the dead process's segment
# (fastrtps_<id>, with its lock file fastrtps_<id>_el) is left, and so is every port file
# (fastrtps_port<N>, its lock files _el and _sl, sem.fastrtps_port<N>_mutex) it had open,
# because a port counts its users inside itself and a killed user never signs off.
# `fastdds shm clean` (Fast DDS's own tool) removes the segments whose lock no live process
# holds, but leaves such ports. Of DOMAIN's port files (lg_shm_files), those of the ports that no
# live process maps are removed here. Only DOMAIN's: another run, on a domain of its own, may be
# opening its ports right now. Sets LG_SHM_REMOVED (files removed).
lg_clean_shm() {
  local file port mapped report
  LG_SHM_REMOVED=0
  if command -v fastdds > /dev/null; then
    # "N zombie ports cleaned", "N zombie segments cleaned": two files each (and a mutex per port)
    report="$(fastdds shm clean 2>/dev/null || true)"
    LG_SHM_REMOVED=$(awk '/zombie segments cleaned/ { n += 2 * $1 } /zombie ports cleaned/ { n += 3 * $1 }
                          END { print n + 0 }' <<< "$report")
  fi
  mapped=" $(cat /proc/[0-9]*/maps 2>/dev/null | grep -o '/dev/shm/fastrtps_port[0-9]*' | sort -u |
             sed 's|.*port||' | tr '\n' ' ' || true) "
  while read -r file; do
    [ -n "$file" ] || continue
    port="${file##*fastrtps_port}"
    port="${port%%_*}"
    case "$mapped" in *" $port "*) continue ;; esac
    rm -f "$file" && LG_SHM_REMOVED=$(( LG_SHM_REMOVED + 1 ))
  done < <(lg_shm_files "$1")
  return 0
}

# The Fast DDS shared-memory files of DOMAIN's ports (port files, their lock files and
# mutexes), in use or not, one per line: what lg_clean_shm removes of those nobody maps.
lg_shm_files() {
  local first=$(( 7400 + 250 * $1 )) file port
  for file in /dev/shm/fastrtps_port* /dev/shm/sem.fastrtps_port*; do
    [ -e "$file" ] || continue
    port="${file##*fastrtps_port}"
    port="${port%%_*}"
    case "$port" in ''|*[!0-9]*) continue ;; esac
    [ "$port" -ge "$first" ] && [ "$port" -le $(( first + 249 )) ] && echo "$file"
  done
  return 0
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
