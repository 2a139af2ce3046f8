# Pouring: the bowl has moved since training; the robot pours where it used to be.
name: pouring
title: Pour the cup into the bowl
description: >
  The robot pours a cup into a bowl on the table. Since training the bowl has been
  moved, and the skill still pours at the old spot, onto the bare table.
domain: domains/kitchen.yaml
intended:
  - constraint: above(cup, bowl)
example_explanation: Pour into the bowl, the cup has to be over the bowl.
failure_summary: The robot poured the drink onto the table, where the bowl used to be.

# Planning sections; every field is documented in handoff.yaml.
scene:
  robot: sawyer.urdf
  held: {object: cup, model: cup.sdf}
  person: alex
  objects:
    table:  {model: table.sdf,  position: [0.85, 0.0, 0.0], radius: 0.4, height: 0.75}
    # The bowl stood at [0.8, -0.25] during training; it has been moved here.
    bowl:   {model: bowl.sdf,   position: [0.72, 0.22, 0.75], radius: 0.09, height: 0.07}
    laptop: {model: laptop.sdf, position: [1.12, -0.3, 0.75], yaw_deg: 20, radius: 0.16, height: 0.2}
    plate:  {model: plate.sdf,  position: [0.72, 0.5, 0.75], radius: 0.11, height: 0.015}
    book:   {model: book.sdf,   position: [1.1, 0.3, 0.75], yaw_deg: -15, radius: 0.12, height: 0.03}
    bottle: {model: bottle.sdf, position: [0.5, -0.62, 0.75], radius: 0.035, height: 0.25}
    vase:   {model: vase.sdf,   position: [1.2, 0.66, 0.75], radius: 0.05, height: 0.3}
    phone:  {model: phone.sdf,  position: [1.1, 0.55, 0.75], radius: 0.08, height: 0.01}
    sponge: {model: sponge.sdf, position: [0.55, -0.3, 0.75], radius: 0.06, height: 0.03}
  humans:
    alex:  {model: seated_person.sdf,   position: [1.62, 0.0, 0.0], yaw_deg: 180}
    sam:   {model: standing_person.sdf, position: [-0.3, -1.3, 0.0], yaw_deg: 90}
    child: {model: child.sdf,           position: [0.6, 1.4, 0.0], yaw_deg: -90}
  body_parts:
    alex_head:  {person: alex, prefix: head}
    alex_hands: {person: alex, prefix: hand}

skill:
  kind: pour
  target: bowl                              # the object poured into (pour_offset_m measures from its centre)
  start: {cup: [0.5, 0.3, 0.98]}
  goal:                                     # anywhere over the table at pouring height ...
    cup: [0.8, 0.0, 0.97]
    tolerance: [0.2, 0.45, 0.08]
    tilt_deg: 100                           # ... with the cup tipped over: that is the pour
  demonstration:                            # trained with the bowl at [0.8, -0.25]
    weight: 10
    waypoints:
      - {s: 0.5, cup: [0.72, -0.1, 1.03], tilt_deg: 10}
      - {s: 0.8, cup: [0.8, -0.25, 0.98], tilt_deg: 20}
      - {s: 1.0, cup: [0.8, -0.25, 0.96], tilt_deg: 100}
  keep_clear: {objects: [table, laptop], clearance: 0.01}
  action_segment: [0.8, 1.0]                # the pour itself
  seed_deg: [0, -40, 0, 80, 0, 50, 0]
  duration: {min: 1.0, max: 8.0, cost: 1.0}
  path_energy_cost: 1.0
  control_points: 10
  constraint_samples: 10
  verify_samples: 120
  timeout_s: 5.0

intent:
  summary: the drink lands in the bowl (the cup stays over its 9 cm opening while pouring)
  require:
    - {metric: pour_offset_m, at_most: 0.09}
