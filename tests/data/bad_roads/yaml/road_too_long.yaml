name: long chain
segments:
  - {type: line, length_m: 60000}
  - {type: line, length_m: 60000}
