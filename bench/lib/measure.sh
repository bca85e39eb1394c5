# shellcheck shell=bash
# What the benchmark scripts measure a run with (bench/latency, bench/fleet): the machine's CPU
# counters, one process's CPU time polled without forking, and percentiles of a latency file.
# Source it: functions, and the cpu_lines array cpu_line appends to.

# CPU time counters of the whole machine (jiffies): "busy total".
cpu_jiffies() { awk '/^cpu / { idle = $5 + $6; t = 0; for (i = 2; i <= 9; i++) t += $i; print t - idle, t }' /proc/stat; }
busy_percent() {  # busy_percent "B0 T0" "B1 T1"
  awk -v a="$1" -v b="$2" 'BEGIN { split(a, x, " "); split(b, y, " ");
    dt = y[2] - x[2]; printf "%.0f\n", (dt > 0) ? 100 * (y[1] - x[1]) / dt : 0 }'
}
load1() { cut -d' ' -f1 /proc/loadavg; }

# cpu_poll PIDFILE OUT: until killed, every second writes to OUT each "name pid" of PIDFILE with
# the newest CPU time (utime + stime, ms) seen while it ran, so the figure survives its exit.
# Bash builtins only: a fork and exec per sample cost milliseconds of CPU on these VMs, and
# showed up in both sides' p99.
cpu_poll() {
  local pidfile="$1" out="$2" name pid line rest tick pause
  tick=$(getconf CLK_TCK)
  exec {pause}<> <(:)   # read -t on a pipe nobody writes: a sleep without a process
  declare -A last=()
  local -a f
  while :; do
    if [ -f "$pidfile" ]; then
      while read -r name pid; do
        if { read -r line < "/proc/$pid/stat"; } 2>/dev/null; then
          rest=${line##*) }   # the fields after "(comm)": state is f[0], utime f[11], stime f[12]
          read -r -a f <<< "$rest"
          last[$name]=$(( (f[11] + f[12]) * 1000 / tick ))
        fi
      done < "$pidfile"
      for name in "${!last[@]}"; do printf '%s %s\n' "$name" "${last[$name]}"; done > "$out"
    fi
    read -r -t 1 -u "$pause" || true
  done
}
# cpu_line FILE STATES: "name us/state ..." from cpu_poll's file, start-up included.
cpu_line() {
  [ -s "$1" ] || return 0
  local line
  line=$(sort "$1" | awk -v n="$2" '{ s = s sprintf(" %s %.0f", $1, $2 * 1000 / n); t += $2 }
    END { printf "cpu per state (us, start-up included):%s; total %.0f", s, t * 1000 / n }')
  echo "     $line"
  cpu_lines+=("run $3 $4: $line")
}
declare -a cpu_lines=()

# stats FILE: "n p50_us p99_us max_us" of a file of latencies in ns (one per line), nearest
# rank; "0 - - -" when empty.
stats() {
  sort -n "$1" | awk '{ v[NR] = $1 } END {
    if (NR == 0) { print "0 - - -"; exit }
    r50 = int(0.5 * NR); if (r50 < 0.5 * NR) r50++
    r99 = int(0.99 * NR); if (r99 < 0.99 * NR) r99++
    printf "%d %.1f %.1f %.1f\n", NR, v[r50] / 1e3, v[r99] / 1e3, v[NR] / 1e3 }'
}

