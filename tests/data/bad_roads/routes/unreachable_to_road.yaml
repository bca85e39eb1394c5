start: {road: "0", lane: -1}
to_road: "3"
