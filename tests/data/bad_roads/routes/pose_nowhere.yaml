start: {x_m: 5000, y_m: 5000, heading_deg: 0}
