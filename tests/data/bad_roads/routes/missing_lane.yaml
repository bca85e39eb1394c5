start: {road: "2", lane: -7}
