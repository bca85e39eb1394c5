name: long
segments:
  - {type: line, length_m: 1.0e8}
