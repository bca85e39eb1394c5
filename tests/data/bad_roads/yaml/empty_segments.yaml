name: empty
segments: []
