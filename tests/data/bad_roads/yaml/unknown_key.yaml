name: k
segments:
  - type: line
    length_m: 10
    bank_dg: 5
