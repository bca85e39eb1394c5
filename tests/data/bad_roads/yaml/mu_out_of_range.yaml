name: mu
defaults:
  mu_x: 0.8
  mu_y: 3.5
segments:
  - {type: line, length_m: 10}
