#!/usr/bin/env bash
# paper_figures.sh [--out DIR] [--no-plots]: regenerates the DIP paper's studies (figures 4-9,
# docs/model.md section 11, docs/paper_studies.md) from config/scenarios/paper/*.yaml.
#   - builds batch_runner first when it is missing (launch_scripts/build.sh; LEANGUARD_BUILD_DIR
#     or LEANGUARD_BIN_DIR choose the build, as for run_batch.sh);
#   - runs every variant with the batch runner: DIR/<fig>/<variant>.csv is that run's trace.csv;
#   - DIR/<fig>.png: phi_equ, phi_min, phi_max and the measured roll (deg) against time (s),
#     one panel per variant (gnuplot, pngcairo or png);
#   - DIR/index.csv: figure, variant, scenario file, trace, steady window (s_m), first event;
#     DIR/summary.csv: per variant, means over the steady part of the turn (the window), in deg.
# Default DIR: out/paper. Exit 0 when every run finished without a loss-of-control event and
# every figure was written, 1 otherwise.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$repo/out/paper"
plots=1
while [ $# -gt 0 ]; do
  case "$1" in
    --out) [ $# -ge 2 ] || { echo "paper_figures.sh: --out needs a value" >&2; exit 2; }
           out="$2"; shift 2 ;;
    --out=*) out="${1#--out=}"; shift ;;
    --no-plots) plots=0; shift ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "paper_figures.sh: unknown argument $1 (usage: paper_figures.sh [--out DIR] [--no-plots])" >&2; exit 2 ;;
  esac
done
bin_dir="${LEANGUARD_BIN_DIR:-${LEANGUARD_BUILD_DIR:-$repo/build}/bin}"
if [ ! -x "$bin_dir/batch_runner" ]; then
  "$repo/launch_scripts/build.sh" >&2
fi
runner="$bin_dir/batch_runner"
scenarios="$repo/config/scenarios/paper"
mkdir -p "$out"
out="$(cd "$out" && pwd)"

# figure | figure title
FIGURES="fig4|Fig. 4: adhesion mu_max, 35 km/h, 40 m clothoid into R 60 m
fig5|Fig. 5: speed level on one path (40 m clothoid into R 60 m), mu 0.4
fig6|Fig. 6: curvature profile, 30 km/h, mu 0.4
fig7|Fig. 7: small speed changes in the curve (40 m clothoid into R 60 m), mu 0.3
fig8|Fig. 8: chest lean into the turn, 35 km/h, 40 m clothoid into R 60 m, mu 0.3
fig9|Fig. 9: road bank (phi from the road normal), 35 km/h, 40 m clothoid into R 60 m, mu 0.4"
# figure | variant (= scenario file stem) | panel title | steady window s0 s1 (m along the road)
# The windows are the steady part of each turn: from 50 m after the clothoid's end (140 m; 90 m
# after a step entry at 100 m) to 8 m before the arc's end (288.5 m; R 40 m: 225.7 m), and for
# fig. 7 the hold after the speed change (s 190-220 m); the test also uses the hold before it.
VARIANTS="fig4|fig4_mu08|mu_max 0.8|190 280
fig4|fig4_mu06|mu_max 0.6|190 280
fig4|fig4_mu04|mu_max 0.4|190 280
fig4|fig4_mu02|mu_max 0.2|190 280
fig5|fig5_30kph|30 km/h|190 280
fig5|fig5_40kph|40 km/h|190 280
fig5|fig5_50kph|50 km/h|190 280
fig6|fig6_straight_circle|straight then circle R 60 m|190 280
fig6|fig6_clothoid_entry|40 m clothoid entry into R 60 m (s 100-140 m)|190 280
fig6|fig6_tighter_circle|straight then tighter circle R 40 m|150 215
fig7|fig7_28_31kph|28 -> 31 km/h between s = 190 and 220 m|240 280
fig7|fig7_32_38kph|32 -> 38 km/h between s = 190 and 220 m|240 280
fig8|fig8_chest0deg|chest upright (0 deg)|190 280
fig8|fig8_chest2deg|chest 2 deg into the turn|190 280
fig8|fig8_chest10deg|chest 10 deg into the turn|190 280
fig9|fig9_bank3|bank +3 deg (adverse)|190 280
fig9|fig9_bank0|no bank|190 280
fig9|fig9_bankm5|bank -5 deg (into the turn)|190 280
fig9|fig9_bankm10|bank -10 deg (into the turn)|190 280"

# Means over a steady window of one trace, by column name: prints
# rows u_kph phi_equ phi_min phi_max roll bank (deg) util_equ_max util_now_max |Mrider|max event
steady_stats() {
  awk -F, -v s0="$2" -v s1="$3" '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $c["event"] != "" && ev == "" { ev = $c["event"] }
    $c["s_m"] + 0 >= s0 && $c["s_m"] + 0 <= s1 {
      n++; d = 180 / 3.14159265358979
      u += $c["speed_mps"] * 3.6; e += $c["phi_equ_rad"] * d; lo += $c["phi_min_rad"] * d
      hi += $c["phi_max_rad"] * d; r += $c["roll_rad"] * d; b += $c["bank_rad"] * d
      ue = $c["util_equ_front"] > $c["util_equ_rear"] ? $c["util_equ_front"] : $c["util_equ_rear"]
      un = $c["util_now_front"] > $c["util_now_rear"] ? $c["util_now_front"] : $c["util_now_rear"]
      if (ue > uem) uem = ue; if (un > unm) unm = un
      m = $c["rider_torque_nm"] < 0 ? -$c["rider_torque_nm"] : $c["rider_torque_nm"]; if (m > mm) mm = m
    }
    END {
      if (n == 0) { print 0, "nan nan nan nan nan nan nan nan nan", (ev == "" ? "none" : ev); exit }
      printf "%d %.3f %.4f %.4f %.4f %.4f %.3f %.4f %.4f %.2f %s\n", n, u / n, e / n, lo / n, hi / n,
             r / n, b / n, uem, unm, mm, (ev == "" ? "none" : ev)
    }' "$1"
}

failed=0
echo "figure,variant,scenario,trace,window_s0_m,window_s1_m,first_event" > "$out/index.csv"
echo "figure,variant,rows,speed_kph,phi_equ_deg,phi_min_deg,phi_max_deg,roll_deg,bank_deg,util_equ_max,util_now_max,rider_torque_abs_max_nm,first_event" > "$out/summary.csv"
while IFS='|' read -r fig variant title window; do
  mkdir -p "$out/$fig"
  tmp="$out/$fig/.$variant"
  if ! "$runner" "$scenarios/$variant.yaml" --out "$tmp" > "$out/$fig/$variant.log" 2>&1; then
    echo "paper_figures.sh: $variant failed (see $out/$fig/$variant.log)" >&2
    failed=1; continue
  fi
  mv "$tmp/trace.csv" "$out/$fig/$variant.csv"; rmdir "$tmp"
  header="$(head -1 "$out/$fig/$variant.csv")"
  case ",$header," in
    *,phi_equ_rad,*) ;;
    *) echo "paper_figures.sh: $variant: trace has no risk columns (phi_equ_rad...): rebuild batch_runner" >&2
       failed=1; continue ;;
  esac
  read -r s0 s1 <<< "$window"
  stats="$(steady_stats "$out/$fig/$variant.csv" "$s0" "$s1")"
  event="${stats##* }"
  echo "$fig,$variant,config/scenarios/paper/$variant.yaml,$fig/$variant.csv,$s0,$s1,$event" >> "$out/index.csv"
  echo "$fig,$variant,$(tr ' ' ',' <<< "$stats")" >> "$out/summary.csv"
  printf '%-22s %s\n' "$variant" "$(sed -n 1p "$out/$fig/$variant.log")"
  if [ "$event" != none ]; then
    echo "paper_figures.sh: $variant ended in a loss of control ($event)" >&2
    failed=1
  fi
done <<< "$VARIANTS"

if [ "$plots" = 1 ]; then
  if ! command -v gnuplot > /dev/null; then
    echo "paper_figures.sh: gnuplot not found (launch_scripts/install_deps.sh installs gnuplot-nox)" >&2
    exit 1
  fi
  if gnuplot -e "set terminal" 2>&1 | grep -q pngcairo; then
    term="pngcairo enhanced font 'Sans,10'"
  else
    term="png enhanced font 'Sans,10'"
  fi
  while IFS='|' read -r fig ftitle; do
    mapfile -t rows < <(grep "^$fig|" <<< "$VARIANTS")
    n=${#rows[@]}
    if [ "$n" -eq 4 ]; then layout="2,2"; width=1400; height=900; else
      layout="$n,1"; width=1100; height=$((300 * n + 60)); fi
    # one y range for all panels of a figure: the span of phi_min, phi_max, roll over all runs
    yr="$(for r in "${rows[@]}"; do IFS='|' read -r _ v _ _ <<< "$r"; f="$out/$fig/$v.csv"
            [ -f "$f" ] && cat "$f"; done | awk -F, '
      /^t_s/ { for (i = 1; i <= NF; i++) c[$i] = i; next }
      { d = 180 / 3.14159265358979
        for (k = 0; k < 3; k++) { name = k == 0 ? "phi_min_rad" : (k == 1 ? "phi_max_rad" : "roll_rad")
          if ($c[name] == "") continue; x = $c[name] * d
          if (!init || x < lo) lo = x; if (!init || x > hi) hi = x; init = 1 } }
      END { lo = 5 * int(lo / 5 - 1); hi = 5 * int(hi / 5 + 1); print lo ":" hi }')"
    {
      echo "set terminal $term size $width,$height"
      echo "set output '$out/$fig.png'"
      echo "set datafile separator ','"
      echo "set datafile missing ''"
      echo "set encoding utf8"
      echo "set multiplot layout $layout title \"$ftitle   (left turn: roll < 0, docs/model.md section 1)\" noenhanced font ',13'"
      echo "set grid; set key outside right top box samplen 2 font ',9'"
      echo "set xlabel 'time t (s)'; set ylabel 'roll angle (deg)'"
      echo "set yrange [$yr]"
      echo "d = 180 / pi"
      for r in "${rows[@]}"; do
        IFS='|' read -r _ v title window <<< "$r"
        read -r s0 s1 <<< "$window"
        f="$out/$fig/$v.csv"
        # the steady window as a shaded band: its first and last time
        read -r t0 t1 <<< "$(awk -F, -v s0="$s0" -v s1="$s1" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
          $c["s_m"] + 0 >= s0 && $c["s_m"] + 0 <= s1 { if (t0 == "") t0 = $c["t_s"]; t1 = $c["t_s"] }
          END { print (t0 == "" ? 0 : t0), (t1 == "" ? 0 : t1) }' "$f")"
        echo "set title \"$title   [$v]\" noenhanced"
        echo "unset object 1; set object 1 rectangle from $t0, graph 0 to $t1, graph 1 behind fillcolor rgb '#ececec' fillstyle solid noborder"
        echo "plot '$f' using 't_s':(column('phi_max_rad')*d) with lines lw 2 lc rgb '#1f77b4' title 'φ_{max}', \\"
        echo "     '' using 't_s':(column('phi_min_rad')*d) with lines lw 2 lc rgb '#d62728' title 'φ_{min}', \\"
        echo "     '' using 't_s':(column('roll_rad')*d) with lines lw 1.5 lc rgb 'black' title 'φ measured', \\"
        echo "     '' using 't_s':(column('phi_equ_rad')*d) with lines lw 2.5 dt (6,4) lc rgb '#2ca02c' title 'φ_{equ}', \\"
        echo "     NaN with boxes fillcolor rgb '#ececec' fillstyle solid noborder title 'steady window'"
      done
      echo "unset multiplot"
    } > "$out/$fig.gp"
    if ! gnuplot "$out/$fig.gp" 2> "$out/$fig.gnuplot.log"; then
      echo "paper_figures.sh: gnuplot failed for $fig (see $out/$fig.gnuplot.log)" >&2
      failed=1
    fi
    [ -s "$out/$fig.png" ] || failed=1
  done <<< "$FIGURES"
fi
column -s, -t < "$out/summary.csv" 2> /dev/null || cat "$out/summary.csv"
echo "paper_figures.sh: traces, figures and summary in $out"
exit "$failed"
