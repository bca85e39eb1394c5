start: {road: "2"}
via: ["16"]
