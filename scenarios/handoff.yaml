# Handoff (PARSEC Sec. IV): the robot hands a cup of tea to Alex, who sits across the table,
# but the trained skill tilts the cup on the way and spills it. Faulty training: an
# "upright" constraint the demonstration left out repairs it.
#
# This file is the documented example of the scenario format; pouring.yaml and
# cleaning.yaml use the same fields. Units: metres, degrees, seconds. The world frame
# is on the floor under the robot's pedestal, x points from the robot across the table,
# z up; the robot's arm base sits 0.91 m above the floor.

# --- common fields (read by parsec_tui/scenario.py) -------------------------------------
name: handoff
title: Hand a cup of tea to Alex
description: >
  Sawyer picks the cup up at the near edge of the table and hands it to Alex, who sits
  across the table with a laptop.
domain: domains/kitchen.yaml
# What went wrong, in the words a person watching would use (shown before the dialogue).
failure_summary: The robot tipped the cup on the way to Alex and the tea spilled.
# The constraint(s) the person has in mind; the simulated user answers from these.
intended:
  - {constraint: "upright(cup, angle)", values: {angle: 20 deg}}
example_explanation: You spilled the tea, keep the cup upright when you hand it to me.

# --- planning sections (read by parsec_tui/planning/spec.py) ----------------------------
# scene: every object, person and body part the domain names must be placed here, so
# that every constraint the dialogue can propose can be evaluated.
scene:
  robot: sawyer.urdf            # a file in models/ (or a package:// URL)
  held:                         # the object in the gripper; it sits at the gripper's held_cup frame
    object: cup
    model: cup.sdf
  person: alex                  # who the closest_to_person_m metric measures against
  objects:                      # <domain object>: {model, position [x, y, z] of its base, yaw_deg,
                                #   radius (footprint, used by above/below), height}
    table:  {model: table.sdf,  position: [0.85, 0.0, 0.0], radius: 0.4, height: 0.75}
    bowl:   {model: bowl.sdf,   position: [0.75, -0.45, 0.75], radius: 0.09, height: 0.07}
    laptop: {model: laptop.sdf, position: [1.1, 0.45, 0.75], yaw_deg: -30, radius: 0.16, height: 0.2}
    plate:  {model: plate.sdf,  position: [0.72, 0.5, 0.75], radius: 0.11, height: 0.015}
    book:   {model: book.sdf,   position: [1.08, -0.5, 0.75], yaw_deg: 20, radius: 0.12, height: 0.03}
    bottle: {model: bottle.sdf, position: [0.5, -0.62, 0.75], radius: 0.035, height: 0.25}
    vase:   {model: vase.sdf,   position: [1.2, 0.66, 0.75], radius: 0.05, height: 0.3}
    phone:  {model: phone.sdf,  position: [1.12, -0.3, 0.75], radius: 0.08, height: 0.01}
    sponge: {model: sponge.sdf, position: [0.55, -0.3, 0.75], radius: 0.06, height: 0.03}
  humans:                       # <domain person>: {model, position of the frame on the floor, yaw_deg}
    alex:  {model: seated_person.sdf,   position: [1.62, 0.0, 0.0], yaw_deg: 180}
    sam:   {model: standing_person.sdf, position: [-0.3, -1.3, 0.0], yaw_deg: 90}
    child: {model: child.sdf,           position: [0.6, 1.4, 0.0], yaw_deg: -90}
  body_parts:                   # <domain value>: the person's collision shapes whose names start with prefix
    alex_head:  {person: alex, prefix: head}
    alex_hands: {person: alex, prefix: hand}

# skill: the trained skill. Hard parts (start, goal set, joint limits) always hold; the
# demonstration is a soft learned cost, so a user's constraint can override it.
skill:
  kind: handoff
  start: {cup: [0.6, 0.35, 0.82]}          # cup centre at the start; tilt_deg defaults to 0 (upright)
  goal:                                     # goal set: the cup centre ends inside this box
    cup: [0.97, 0.0, 0.95]
    tolerance: [0.04, 0.06, 0.04]           # half-widths of the box in x, y, z
                                            # (optional tilt_deg: the cup must end at that tilt, +-10)
  demonstration:                            # what the robot was shown: the cup at these normalised times s
    weight: 10                              # how strongly the plan follows it (soft)
    waypoints:
      - {s: 0.35, cup: [0.72, 0.25, 1.02], tilt_deg: 45}
      - {s: 0.65, cup: [0.86, 0.1, 1.02], tilt_deg: 65}
      - {s: 1.0, cup: [0.97, 0.0, 0.95], tilt_deg: 40}
  keep_clear:                               # hard: the robot and the cup never come closer than
    objects: [table, laptop]                #   clearance (m) to these objects
    clearance: 0.01
  action_segment: [0.8, 1.0]                # the part of the motion where the skill does its job
                                            # (constraints such as above() apply here)
  action_name: the handover                 # how questions name that part ("... during the handover?");
                                            # optional: from kind (pour, handoff, carry, move, place,
                                            # clear, wipe), else "the motion"
  seed_deg: [0, -40, 0, 80, 0, 50, 0]      # joint angles the inverse kinematics starts from
  duration: {min: 1.0, max: 8.0, cost: 1.0} # seconds; cost per second
  path_energy_cost: 1.0
  control_points: 10                        # B-spline control points of the trajectory
  constraint_samples: 10                    # normalised times each bound is enforced at
  verify_samples: 120                       # dense samples the verifier checks (>= 100)
  timeout_s: 5.0                            # a re-plan that takes longer is reported as a time-out

# intent: what the person actually needs. The baseline must fail it; the repair must pass it.
# Each check states a domain predicate over the motion, with any values of the domain
# (lifted arguments may be left out) and a value with its unit:
#   {holds: "upright(cup)", at_most: 25 deg}             the worst tilt over the motion
#   {holds: "min_distance(cup, laptop)", at_least: 20 cm} the closest approach
#   {holds: "max_distance(bowl, table)", at_most: 15 cm}  the widest gap between them
#   {holds: "max_speed(arm)", at_most: 30 cm/s}          the top speed
#   {holds: "above(cup, bowl)", during: action}           holds at every moment of the segment
#   {never: "above(cup, laptop)"}                         holds at no moment of the motion
# during: whole | action (skill.action_segment); the default is the predicate's own
# segment (above: the action; the others: the whole motion; never: the whole motion).
# Each check is reported by name ("min_distance(cup, laptop)") in `run --json` and the
# plan pane. The older named metrics still work: max_cup_tilt_deg (the held object's
# tilt), closest_to_person_m (the arm vs scene.person), pour_offset_m (needs skill.target).
# `parsec-tui check SCENARIO` plans the baseline and the intended fix (docs/SCENARIOS.md).
intent:
  summary: the tea reaches Alex without spilling (cup tilt stays under 25 degrees)
  require:
    - {metric: max_cup_tilt_deg, at_most: 25}
