name: unknown_key
segments:
  - type: line
    lenght_m: 10
