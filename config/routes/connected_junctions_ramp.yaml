# connected_junctions_simple.xodr (two junctions back to back): road 1's outer lane -2 into the
# ramp lane of connecting road 12, straight on through connecting road 22 of the second
# junction, and onto road 2.
start: {road: "1", lane: -2}
through: ["12"]
at_junctions: straightest
