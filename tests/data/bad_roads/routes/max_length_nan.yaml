start: {road: "2"}
max_length_m: .nan
