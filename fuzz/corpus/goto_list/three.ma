behavior_name=goto_list
# synthetic seed
<start:b_arg>
	b_arg: num_legs_to_run(nodim) -2
	b_arg: start_when(enum) 0 # BAW_IMMEDIATELY
	b_arg: list_stop_when(enum) 7
	b_arg: list_when_wpt_dist(m) 100
	b_arg: initial_wpt(enum) 0
	b_arg: num_waypoints(nodim) 3
<end:b_arg>
<start:waypoints>
-12406.1200	4439.3000  # wpt 1
-12507.75 4439.36
-12450.22 4438.8
<end:waypoints>
