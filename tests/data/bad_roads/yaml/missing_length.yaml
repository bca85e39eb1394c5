name: missing
segments:
  - {type: line}
