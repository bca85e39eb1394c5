name: patch
segments:
  - {type: line, length_m: 100}
adhesion_patches:
  - {s_start_m: 90, s_end_m: 120, mu_x: 0.3}
