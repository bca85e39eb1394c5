name: syntax
segments:
  - {type: line, length_m: 10
  - {type: line, length_m: 5}
