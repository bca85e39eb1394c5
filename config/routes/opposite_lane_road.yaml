# oppositeLaneRoad.xodr: three roads whose middle one points the other way, so it is driven
# against its s; lane links turn the right lane into its left lane 1 there.
start: {road: "0", lane: -1}
