name: start
start: {x_m: 0, y_m: 0, heading_rad: 1.0}
segments:
  - {type: line, length_m: 10}
