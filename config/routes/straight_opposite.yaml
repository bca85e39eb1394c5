# straight_2x100m_opposite.xodr: two roads joined end to end, the second driven against its s.
start: {road: "1", lane: -1}
