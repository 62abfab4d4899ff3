BEHAVIOR_NAME = goto_list
<start:b_arg>
b_arg: num_waypoints(nodim) 1
b_arg: initial_wpt(enum) -1
<end:b_arg>
<start:waypoints>
54.00 -6930.5
-17959.9999 8959.9999
<end:waypoints>
