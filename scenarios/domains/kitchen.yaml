# The kitchen-table domain: everything the robot can talk about in its scenes.
#
# A domain has parameter *types* and constraint *functions* (PARSEC, Sec. III).
#
# types.<name>:
#   kind:      discrete (a finite set of values) or lifted (a continuous quantity)
#   noun:      how a question names the type ("one of the objects")
#   unit:      lifted only; the SI unit values are stored in (m, deg, m/s)
#   exact:     E, words that match with score 1 (compared after lemmatising); an entry
#              of several words is a phrase ("keep clear"), matched before single
#              words; "one's" in a phrase stands for any possessive ("keep your ...")
#   similar:   N, WordNet synset names (cup.n.01) or plain lemmas; a word of the
#              explanation scores its best WordNet similarity to these
#   (`parsec-tui words propose` proposes E from N for review: docs/DOMAIN_WORDS.md;
#   a word commented out in an exact list was reviewed and rejected, for the reason given)
#   values:    discrete only; <value name>: {label, exact, similar, part_of}
#              part_of: another value of the type this one is a part of (Alex's
#              head of Alex); a part is meant less often than its whole unless named
#   phrase:    lifted only; how a question says an unknown value ("some distance")
#
# functions[]: one entry per constraint *variant* (name + parameter types).
#   name:      the predicate family the planner knows (upright, above, below,
#              min_distance, max_distance, max_speed)
#   params:    parameter types, in the predicate's argument order
#   symmetric: true when f(a, b, ...) means the same as f(b, a, ...)
#   question:  the yes/no question for the leaf, {0}, {1}, ... are the arguments
#   followup:  the question that asks the lifted value once the leaf is confirmed
#   render:    the constraint in plain words, with the lifted value filled in
#   exact/similar: words that describe the function itself (optional; used by the
#              methods that go beyond the paper, never by nlp/tree/tree-nlp)
name: kitchen-table

types:
  objects:
    kind: discrete
    noun: one of the objects
    exact: [object, thing, item]
    similar: [object.n.01, artifact.n.01, container.n.01]
    values:
      cup:
        label: the cup
        exact: [cup, mug, glass, drink, coffee, tea, water, liquid]
        similar: [cup.n.01, mug.n.04, glass.n.02, beverage.n.01, liquid.n.01]
      bowl:
        label: the bowl
        exact: [bowl, container, receptacle, basin]
        similar: [bowl.n.01, container.n.01, vessel.n.03, dish.n.01]
      table:
        label: the table
        exact: [table, tabletop, surface, counter, desk]
        similar: [table.n.02, furniture.n.01, surface.n.01, desk.n.01]
      laptop:
        label: the laptop
        exact: [laptop, computer, notebook, screen, keyboard]
        similar: [laptop.n.01, computer.n.01, screen.n.03, keyboard.n.01]
      plate:
        label: the plate
        exact: [plate, dish, saucer]
        similar: [plate.n.04, dish.n.01, crockery.n.01]
      book:
        label: the book
        exact: [book, novel, paper, papers]
        similar: [book.n.01, publication.n.01, paper.n.01]
      bottle:
        label: the bottle
        exact: [bottle, flask, jug]
        similar: [bottle.n.01, flask.n.01, jug.n.01]
      vase:
        label: the vase
        exact: [vase, flower, flowers]
        similar: [vase.n.01, flower.n.01, jar.n.01]
      phone:
        label: the phone
        exact: [phone, smartphone, cellphone, mobile]
        similar: [telephone.n.01, cellular_telephone.n.01]
      sponge:
        label: the sponge
        exact: [sponge, cloth, rag, towel]
        similar: [sponge.n.01, cloth.n.01, rag.n.01, towel.n.01]

  humans:
    kind: discrete
    noun: a person
    exact: [person, human, people, someone, somebody, user, me, my, myself]
    similar: [person.n.01, people.n.01, human.n.01]
    values:
      alex:
        label: Alex
        exact: [alex, me, my, myself, seated, sitting, user, operator]
        similar: [person.n.01, user.n.01, operator.n.02]
      alex_head:
        label: Alex's head
        part_of: alex
        exact: [head, face, eyes, eye, nose]
        similar: [head.n.01, face.n.01, eye.n.01]
      alex_hands:
        label: Alex's hands
        part_of: alex
        exact: [hand, hands, arm, arms, finger, fingers, wrist]
        similar: [hand.n.01, arm.n.01, finger.n.01]
      sam:
        label: Sam
        exact: [sam, standing, visitor, guest, colleague, coworker]
        similar: [visitor.n.01, guest.n.01, colleague.n.01]
      child:
        label: the child
        exact: [child, kid, boy, girl, toddler, baby]
        similar: [child.n.01, kid.n.01, baby.n.01]

  robots:
    kind: discrete
    noun: a part of the robot
    exact: [robot, sawyer, machine, arm]
    similar: [robot.n.01, machine.n.01, automaton.n.02]
    values:
      arm:
        label: the robot arm
        exact: [robot, arm, sawyer, you, yourself, itself, machine]
        similar: [robot.n.01, arm.n.01, machine.n.01]
      gripper:
        label: the robot's gripper
        part_of: arm
        exact: [gripper, hand, claw, fingers, grip, grasp]
        similar: [hand.n.01, claw.n.01, clamp.n.01, grip.n.01]
      elbow:
        label: the robot's elbow
        part_of: arm
        exact: [elbow, joint, link]
        similar: [elbow.n.01, joint.n.01]

  distance:
    kind: lifted
    noun: a distance
    unit: m
    phrase: some distance
    exact: [distance, far, farther, further, close, closer, near, nearer, away, space, gap, clearance, approach, proximity, cm, centimeter, centimetre, meter, metre, inch, foot, feet]
    similar: [distance.n.01, near.a.01, far.a.01, proximity.n.01, space.n.01, close.a.01]
  angle:
    kind: lifted
    noun: an angle
    unit: deg
    phrase: some angle
    exact: [angle, tilt, tilted, upright, vertical, level, straight, flat, degree, degrees, tip, tipped, spill, spilled, spilt, lean]
    similar: [angle.n.01, tilt.n.01, upright.s.01, vertical.a.01, level.a.01, spill.v.01, tip.v.01]
  speed:
    kind: lifted
    noun: a speed
    unit: m/s
    phrase: some speed
    exact: [speed, fast, faster, quick, quickly, slow, slower, slowly, velocity, rush, hurry, pace]
    similar: [speed.n.01, fast.a.01, slow.a.01, velocity.n.01, quick.a.01]

functions:
  - name: upright
    params: [objects, angle]
    question: Should I keep {0} upright?
    followup: How far may {0} tilt from upright, at most?
    render: keep {0} upright (tilt at most {1})
    exact: [upright, vertical, level, straight, spill, tilt]
    similar: [upright.s.01, vertical.a.01, spill.v.01]
  - name: upright
    params: [robots, angle]
    question: Should I keep {0} pointing straight down?
    followup: How far may {0} tilt from vertical, at most?
    render: keep {0} vertical (tilt at most {1})
    exact: [upright, vertical, level, straight, tilt]
    similar: [upright.s.01, vertical.a.01]
  - name: above
    params: [objects, objects]
    question: Should {0} be above {1} while I pour?
    render: keep {0} above {1} during the pour
    exact: [above, over, into, onto, top]
    similar: [above.r.02, over.r.04, top.n.01]
  - name: above
    params: [robots, objects]
    question: Should {0} be above {1} while I pour?
    render: keep {0} above {1} during the pour
    exact: [above, over, top]
    similar: [above.r.02, over.r.04]
  - name: below
    params: [objects, objects]
    question: Should {0} stay below {1}?
    render: keep {0} below {1}
    exact: [below, under, underneath, beneath, low, lower]
    similar: [below.r.01, under.r.07, low.a.01]
  - name: below
    params: [robots, objects]
    question: Should {0} stay below {1}?
    render: keep {0} below {1}
    exact: [below, under, underneath, beneath, low, lower]
    similar: [below.r.01, under.r.07, low.a.01]
  - name: min_distance
    params: [objects, humans, distance]
    question: Should I keep {0} away from {1}?
    followup: How far should {0} stay from {1}, at least?
    render: keep {0} at least {2} from {1}
    exact: [away, far, distance, close, near, clearance]
    similar: [distance.n.01, far.a.01, near.a.01]
  - name: min_distance
    params: [robots, humans, distance]
    question: Should {0} stay away from {1}?
    followup: How far should {0} stay from {1}, at least?
    render: keep {0} at least {2} from {1}
    exact: [away, far, distance, close, near, clearance]
    similar: [distance.n.01, far.a.01, near.a.01]
  - name: min_distance
    params: [objects, objects, distance]
    symmetric: true
    question: Should I keep {0} away from {1}?
    followup: How far apart should {0} and {1} stay, at least?
    render: keep {0} at least {2} from {1}
    exact: [away, far, distance, close, near, clearance, hit, bump, knock]
    similar: [distance.n.01, far.a.01, near.a.01, collide.v.01]
  - name: min_distance
    params: [robots, objects, distance]
    question: Should {0} stay away from {1}?
    followup: How far should {0} stay from {1}, at least?
    render: keep {0} at least {2} from {1}
    exact: [away, far, distance, close, near, clearance, hit, bump, knock]
    similar: [distance.n.01, far.a.01, near.a.01, collide.v.01]
  - name: max_distance
    params: [objects, objects, distance]
    symmetric: true
    question: Should I keep {0} close to {1}?
    followup: How close should {0} stay to {1}, at most?
    render: keep {0} within {2} of {1}
    exact: [close, near, within, next, beside]
    similar: [near.a.01, close.a.01]
  - name: max_speed
    params: [objects, speed]
    question: Should I move {0} more slowly?
    followup: How fast may {0} move, at most?
    render: move {0} no faster than {1}
    exact: [slow, slower, slowly, fast, speed, quick, gently, careful]
    similar: [slow.a.01, speed.n.01, fast.a.01]
  - name: max_speed
    params: [robots, speed]
    question: Should {0} move more slowly?
    followup: How fast may {0} move, at most?
    render: move {0} no faster than {1}
    exact: [slow, slower, slowly, fast, speed, quick, gently, careful]
    similar: [slow.a.01, speed.n.01, fast.a.01]
