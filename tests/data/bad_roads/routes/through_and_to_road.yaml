start: {road: "2"}
through: ["16"]
to_road: "3"
