# The duration model of the projected robot (a PR2).  Every figure names its source; CRAM's and
# pycram's projections model no action durations (pycram's execution_delay defaults to 0 s), so the
# manipulation, perception and door figures are OUR ASSUMPTIONS, chosen so that a one-object-per-trip
# table setting for 2-4 persons lands in the range COGITO reports (Fig. 16: 5.4-6.5 min per run;
# Fig. 10: a projected run of 216.41 s).  Units: seconds, metres, radians.
base:
  forward_speed:   {value: 0.55, unit: m/s,    source: "PR2 pr2_navigation_config/move_base/dwa_local_planner.yaml max_vel_x (DESIGN.md facts)"}
  sideways_speed:  {value: 0.10, unit: m/s,    source: "PR2 dwa_local_planner.yaml max_vel_y (DESIGN.md facts)"}
  backward_speed:  {value: 0.10, unit: m/s,    source: "assumption: backing / side-stepping out of a tight spot at the PR2's sideways limit (max_vel_y, DESIGN.md facts)"}
  rotation_speed:  {value: 1.0,  unit: rad/s,  source: "PR2 dwa_local_planner.yaml max_rot_vel (DESIGN.md facts)"}
  acceleration:    {value: 2.5,  unit: m/s2,   source: "PR2 dwa_local_planner.yaml acc_lim_x (DESIGN.md facts)"}
  rotation_accel:  {value: 3.2,  unit: rad/s2, source: "PR2 dwa_local_planner.yaml acc_lim_theta (DESIGN.md facts)"}
  goal_overhead:   {value: 0.5,  unit: s,      source: "assumption: accepting a goal, global planning, final tolerance check"}
perception:
  detect:          {value: 1.5,  unit: s,      source: "assumption: one detection call of a tabletop perception pipeline"}
manipulation:
  pick_up:         {value: 3.5,  unit: s,      source: "assumption: reach 1.5 s + grasp 1.0 s + lift 1.0 s, one arm"}
  pick_up_both:    {value: 5.0,  unit: s,      source: "assumption: coordinated two-arm grasp of a tray"}
  put_down:        {value: 3.0,  unit: s,      source: "assumption: lower 1.5 s + release 0.5 s + retract 1.0 s"}
  put_down_both:   {value: 4.0,  unit: s,      source: "assumption: two-arm placing of a tray"}
  per_stacked:     {value: 0.5,  unit: s,      source: "assumption: extra care per object standing on the carried one"}
devices:
  open_door:       {value: 4.0,  unit: s,      source: "assumption: grasp handle, swing a cupboard door 90 degrees, release"}
  close_door:      {value: 3.0,  unit: s,      source: "assumption: push a cupboard door shut"}
  open_drawer:     {value: 3.0,  unit: s,      source: "assumption: grasp handle, pull 0.4 m, release"}
  close_drawer:    {value: 2.5,  unit: s,      source: "assumption: push a drawer shut"}
  turn_on:         {value: 2.0,  unit: s,      source: "assumption: reach and turn a knob or press a switch"}
  turn_off:        {value: 2.0,  unit: s,      source: "assumption: as turn_on"}
  flip:            {value: 4.0,  unit: s,      source: "assumption: slide a spatula under, turn, lower (pancake)"}
  stir_stroke:     {value: 1.0,  unit: s,      source: "assumption: one stirring stroke"}
  stir_default_strokes: {value: 10, unit: count, source: "assumption: strokes when the plan gives no duration"}
materials:
  fill_overhead:   {value: 3.0,  unit: s,      source: "assumption: place the container under the tap, open and close it"}
  tap_flow:        {value: 0.1,  unit: l/s,    source: "a kitchen faucet delivers about 6 l/min (typical low-flow aerator)"}
  pour_overhead:   {value: 3.0,  unit: s,      source: "assumption: tilt and return"}
  pour_flow:       {value: 0.05, unit: l/s,    source: "assumption: controlled pouring, half the tap flow"}
  default_amount:  {value: 0.25, unit: l,      source: "assumption: one cup when the plan gives no amount"}
