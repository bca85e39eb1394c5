description: no name
segments:
  - {type: line, length_m: 10}
