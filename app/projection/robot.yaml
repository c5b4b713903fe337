# Geometry of the projected robot, a PR2 (Willow Garage).  Sources: PR2 user manual / pr2_description.
name: robot
footprint:     {value: 0.668, unit: m,  source: "PR2 base footprint 668 mm x 668 mm (PR2 user manual)"}
base_height:   {value: 0.35,  unit: m,  source: "pr2_description: base link collision height about 0.35 m"}
torso:         {value: [0.30, 0.30, 1.30], unit: m, source: "assumption: torso column box (x, y, top z) behind the base centre"}
torso_offset:  {value: -0.10, unit: m,  source: "pr2_description: torso_lift_link at x = -0.05..-0.1 m"}
shoulder_y:    {value: 0.188, unit: m,  source: "pr2_description: shoulder_pan joints at y = +-0.188 m"}
shoulder_x:    {value: -0.05, unit: m,  source: "pr2_description: shoulder_pan joints at x = -0.05 m"}
shoulder_z:    {value: [0.80, 1.11], unit: m, source: "pr2_description: shoulder at 0.80 m plus a 0-0.31 m torso lift"}
reach:         {value: 0.85,  unit: m,  source: "pr2_description: upper arm 0.40 m + forearm 0.321 m + wrist to grasp point ~0.13 m"}
payload:       {value: 1.8,   unit: kg, source: "PR2 arm payload 1.8 kg (DESIGN.md facts)"}
min_reach:     {value: 0.25,  unit: m,  source: "assumption: closer than this the arm cannot bend to the target"}
camera:        {value: [-0.05, 0.0, 1.35], unit: m, source: "PR2 head stereo camera about 1.35 m above the floor (torso down)"}
camera_fov:    {value: 90.0,  unit: deg, source: "PR2 wide-angle stereo, about 90 degrees horizontal"}
camera_range:  {value: 3.5,   unit: m,  source: "assumption: range at which tabletop objects are still recognized"}
carry_left:    {value: [0.22, 0.20, 1.00], unit: m, source: "assumption: carry pose above the base front"}
carry_right:   {value: [0.22, -0.20, 1.00], unit: m, source: "assumption: mirror of carry_left"}
carry_both:    {value: [0.42, 0.0, 0.95], unit: m, source: "assumption: a tray held with both hands in front"}
stackable:     {value: [DinnerPlate, DessertPlate, SoupPlate, Bowl-Eating], unit: class, source: "assumption: plates and bowls stack in one gripper"}
two_handed:    {value: [Tray], unit: class, source: "assumption: trays need both hands"}
