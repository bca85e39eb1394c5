# multi_intersections.xodr (63 roads, 5 junctions): from road 196 straight on at every junction,
# until the route would drive a road a second time or reaches a dead end.
start: {road: "196", lane: -1}
at_junctions: straightest
