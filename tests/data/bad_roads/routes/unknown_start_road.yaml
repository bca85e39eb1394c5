start: {road: "99", lane: -1}
