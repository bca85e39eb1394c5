# fabriksgatan.xodr (an urban crossroads, junction 4): from road 2's right lane into the junction,
# a turn along connecting road 16, then road 3, which this way is driven against its s.
start: {road: "2", lane: -1}
through: ["16"]
