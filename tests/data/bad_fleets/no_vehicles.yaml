# line 3
# key 
name: no_vehicles
description: neither vehicles nor generate
