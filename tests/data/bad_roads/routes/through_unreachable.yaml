start: {road: "2", lane: -1}
through: ["8"]
