# Bottle to Sam: the robot picks up a full bottle of water and hands it to Sam, who stands
# right beside it, but whips the arm across so fast that the bottle swings past Sam's
# chest and Sam flinches. The fix: the robot arm moves no faster than about 25 cm/s.
name: bottle_to_sam
title: Hand a bottle of water to Sam
description: >
  Sam stands right beside the robot to take a full bottle of water from the table. The
  trained skill whips the arm across at full speed.
domain: domains/kitchen.yaml
failure_summary: The arm whipped the bottle across so fast that it swung past Sam's chest and Sam flinched.
intended:
  - {constraint: "max_speed(arm, speed)", values: {speed: 25 cm/s}}
example_explanation: Slow down when you hand the bottle to Sam, you came at him way too fast.

# Planning sections; every field is documented in handoff.yaml. The held object is the
# bottle (the skill fields still call the held thing "cup": its origin, its tilt).
scene:
  robot: sawyer.urdf
  held: {object: bottle, model: bottle.sdf}
  person: sam                               # the person handed to
  objects:
    table:  {model: table.sdf,  position: [0.85, 0.0, 0.0], radius: 0.4, height: 0.75}
    cup:    {model: cup.sdf,    position: [0.75, 0.55, 0.8], radius: 0.04, height: 0.1}
    bowl:   {model: bowl.sdf,   position: [0.75, -0.05, 0.75], radius: 0.09, height: 0.07}
    laptop: {model: laptop.sdf, position: [1.1, 0.45, 0.75], yaw_deg: -30, radius: 0.16, height: 0.2}
    plate:  {model: plate.sdf,  position: [1.0, -0.3, 0.75], radius: 0.11, height: 0.015}
    book:   {model: book.sdf,   position: [1.15, 0.05, 0.75], yaw_deg: 20, radius: 0.12, height: 0.03}
    vase:   {model: vase.sdf,   position: [1.2, 0.66, 0.75], radius: 0.05, height: 0.3}
    phone:  {model: phone.sdf,  position: [0.85, 0.2, 0.75], radius: 0.08, height: 0.01}
    sponge: {model: sponge.sdf, position: [0.55, -0.1, 0.75], radius: 0.06, height: 0.03}
  humans:
    alex:  {model: seated_person.sdf,   position: [1.62, 0.0, 0.0], yaw_deg: 180}
    sam:   {model: standing_person.sdf, position: [0.25, -0.95, 0.0], yaw_deg: 90}
    child: {model: child.sdf,           position: [0.6, 1.4, 0.0], yaw_deg: -90}
  body_parts:
    alex_head:  {person: alex, prefix: head}
    alex_hands: {person: alex, prefix: hand}

skill:
  kind: handoff
  start: {cup: [0.65, 0.35, 0.85]}          # the bottle's origin (its base, bottle.sdf): 10 cm over the table
  goal:                                     # into Sam's hands, right beside the robot
    cup: [0.35, -0.62, 1.0]
    tolerance: [0.04, 0.04, 0.04]
  demonstration:
    weight: 10
    waypoints:
      - {s: 0.5, cup: [0.7, -0.3, 1.05]}
      - {s: 1.0, cup: [0.35, -0.62, 1.0]}
  keep_clear: {objects: [table], clearance: 0.01}
  action_segment: [0.6, 1.0]                # the approach to Sam and the handover
  seed_deg: [0, -40, 0, 80, 0, 50, 0]
  duration: {min: 1.0, max: 10.0, cost: 1.0}
  path_energy_cost: 1.0
  control_points: 10
  constraint_samples: 10
  verify_samples: 120
  timeout_s: 5.0

intent:
  summary: the arm moves the bottle gently past Sam (never faster than 30 cm/s)
  require:
    - {holds: "max_speed(arm)", at_most: 30 cm/s}
