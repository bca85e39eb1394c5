name: steep
segments:
  - {type: line, length_m: 100}
  - {type: line, length_m: 100, grade_deg: 20}
