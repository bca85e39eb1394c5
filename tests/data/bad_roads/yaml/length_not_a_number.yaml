name: text
segments:
  - {type: line, length_m: ten}
