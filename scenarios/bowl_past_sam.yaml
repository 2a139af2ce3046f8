# Bowl past Sam (written in session 10, a two-fault scenario): the robot sets a bowl of
# soup down on a plate at the right of the table, but its trained path swings the arm out
# over the near corner, right up against Sam who stands there, and sets the bowl down
# beside the plate instead of on it. The fix needs two constraints: keep the bowl over
# the plate while setting it down, and keep the robot arm at least about 30 cm from Sam.
name: bowl_past_sam
title: Set the soup on the plate without crowding Sam
description: >
  Sam stands at the near right corner of the table. The robot sets a bowl of soup down on
  the plate, but swings its arm out into Sam and puts the bowl next to the plate.
domain: domains/kitchen.yaml
failure_summary: The robot swung its arm right up against Sam and set the bowl down beside the plate, not on it.
intended:
  - {constraint: "above(bowl, plate)"}
  - {constraint: "min_distance(arm, sam, distance)", values: {distance: 30 cm}}
example_explanation: Put the bowl on the plate, and keep the arm away from Sam.

# Planning sections; every field is documented in handoff.yaml. The held object is the
# bowl (the skill fields still call the held thing "cup").
scene:
  robot: sawyer.urdf
  held: {object: bowl, model: bowl.sdf}
  person: sam
  objects:
    table:  {model: table.sdf,  position: [0.85, 0.0, 0.0], radius: 0.4, height: 0.75}
    cup:    {model: cup.sdf,    position: [1.1, 0.25, 0.8], radius: 0.04, height: 0.1}
    laptop: {model: laptop.sdf, position: [1.0, 0.45, 0.75], yaw_deg: -30, radius: 0.16, height: 0.2}
    plate:  {model: plate.sdf,  position: [0.78, -0.2, 0.75], radius: 0.03, height: 0.015}
    book:   {model: book.sdf,   position: [1.15, 0.0, 0.75], radius: 0.12, height: 0.03}
    bottle: {model: bottle.sdf, position: [1.15, -0.62, 0.75], radius: 0.035, height: 0.25}
    vase:   {model: vase.sdf,   position: [1.2, 0.66, 0.75], radius: 0.05, height: 0.3}
    phone:  {model: phone.sdf,  position: [0.95, 0.05, 0.75], radius: 0.08, height: 0.01}
    sponge: {model: sponge.sdf, position: [0.55, 0.2, 0.75], radius: 0.06, height: 0.03}
  humans:
    alex:  {model: seated_person.sdf,   position: [1.62, 0.3, 0.0], yaw_deg: 180}
    sam:   {model: standing_person.sdf, position: [0.3, -0.92, 0.0], yaw_deg: 90}
    child: {model: child.sdf,           position: [0.6, 1.4, 0.0], yaw_deg: -90}
  body_parts:
    alex_head:  {person: alex, prefix: head}
    alex_hands: {person: alex, prefix: hand}

skill:
  kind: place
  start: {cup: [0.68, 0.4, 0.84]}           # the bowl's base, just above the left of the table
  goal:                                     # set down at the right, the plate in the box
    cup: [0.8, -0.25, 0.83]
    tolerance: [0.06, 0.08, 0.03]
  demonstration:                            # trained out wide over the near corner, down beside the plate
    weight: 10
    waypoints:
      - {s: 0.5, cup: [0.45, -0.62, 1.0]}
      - {s: 1.0, cup: [0.84, -0.31, 0.83]}
  keep_clear: {objects: [table], clearance: 0.01}
  action_segment: [0.8, 1.0]                # setting the bowl down
  seed_deg: [0, -40, 0, 80, 0, 50, 0]
  duration: {min: 3.0, max: 8.0, cost: 1.0}
  path_energy_cost: 1.0
  control_points: 10
  constraint_samples: 16
  verify_samples: 120
  timeout_s: 5.0

intent:
  summary: the bowl ends on the plate and the arm keeps clear of Sam (25 cm)
  require:
    - {holds: "above(bowl, plate)", during: action}
    - {holds: "min_distance(arm, sam)", at_least: 25 cm}
