# consecutive_roads.xodr: four roads linked end to start, followed by their links.
start: {road: "0", lane: -1}
