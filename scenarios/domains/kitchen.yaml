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
#   point_motion: true when what it bounds is the motion of its one thing's reference point
#              (a top speed), not the thing's shape or place: on things the motion carries
#              rigidly together (the held thing, the hand holding it) it is one fix
#   whole_bounds_parts: true when its bound on a whole holds for each of the whole's parts
#              (part_of): a minimum distance from Alex is one from Alex's head, since the
#              distance between shapes is the least over their parts; a person who wants the
#              arm away from Alex's head says yes to keeping it away from Alex
#   question:  the yes/no question for the leaf, {0}, {1}, ... are the arguments; {action} is
#              the scenario's name for its main motion ("the pour": skill.action_name, or
#              one derived from skill.kind)
#   followup:  the question that asks the lifted value once the leaf is confirmed
#   render:    the constraint in plain words, with the lifted value filled in
#   exact/similar: words that describe the function itself (optional; used by the
#              methods that go beyond the paper, never by nlp/tree/tree-nlp)
name: kitchen-table

types:
  objects:
    kind: discrete
    noun: one of the objects
    exact: [object, thing, item,
      # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
      physical object,       # synonym in object.n.01
      artefact,              # synonym in artifact.n.01
      artifact,              # synonym in artifact.n.01
      # container,             # rejected: already names bowl; synonym in container.n.01
    ]
    similar: [object.n.01, artifact.n.01, container.n.01]
    values:
      cup:
        label: the cup
        exact: [cup, mug, glass, drink, coffee, tea, water, liquid,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          drinking glass,        # synonym in glass.n.02
          beverage,              # synonym in beverage.n.01
          drinkable,             # synonym in beverage.n.01
          potable,               # synonym in beverage.n.01
        ]
        similar: [cup.n.01, mug.n.04, glass.n.02, beverage.n.01, liquid.n.01]
      bowl:
        label: the bowl
        exact: [bowl, container, receptacle, basin,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          # vessel,                # rejected: 0 of its 12 uses in SemCor; synonym in vessel.n.03
          # dish,                  # rejected: already names plate; synonym in dish.n.01
        ]
        similar: [bowl.n.01, container.n.01, vessel.n.03, dish.n.01]
      table:
        label: the table
        exact: [table, tabletop, surface, counter, desk,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          article of furniture,  # synonym in furniture.n.01
          furniture,             # synonym in furniture.n.01
          piece of furniture,    # synonym in furniture.n.01
        ]
        similar: [table.n.02, furniture.n.01, surface.n.01, desk.n.01]
      laptop:
        label: the laptop
        exact: [laptop, computer, notebook, screen, keyboard,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          laptop computer,       # synonym in laptop.n.01
          computing device,      # synonym in computer.n.01
          computing machine,     # synonym in computer.n.01
          data processor,        # synonym in computer.n.01
          electronic computer,   # synonym in computer.n.01
          information processing system, # synonym in computer.n.01
          crt screen,            # synonym in screen.n.03
        ]
        similar: [laptop.n.01, computer.n.01, screen.n.03, keyboard.n.01]
      plate:
        label: the plate
        exact: [plate, dish, saucer,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          crockery,              # synonym in crockery.n.01
          dishware,              # synonym in crockery.n.01
        ]
        similar: [plate.n.04, dish.n.01, crockery.n.01]
      book:
        label: the book
        exact: [book, novel, paper, papers,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          publication,           # synonym in publication.n.01
        ]
        similar: [book.n.01, publication.n.01, paper.n.01]
      bottle:
        label: the bottle
        exact: [bottle, flask, jug]
        similar: [bottle.n.01, flask.n.01, jug.n.01]
      vase:
        label: the vase
        exact: [vase, flower, flowers,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          jar,                   # synonym in jar.n.01
        ]
        similar: [vase.n.01, flower.n.01, jar.n.01]
      phone:
        label: the phone
        exact: [phone, smartphone, cellphone, mobile,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          telephone,             # synonym in telephone.n.01
          telephone set,         # synonym in telephone.n.01
          # cell,                  # rejected: sense 5 of 7 of the noun; synonym in cellular_telephone.n.01
          cellular phone,        # synonym in cellular_telephone.n.01
          cellular telephone,    # synonym in cellular_telephone.n.01
          mobile phone,          # synonym in cellular_telephone.n.01
        ]
        similar: [telephone.n.01, cellular_telephone.n.01]
      sponge:
        label: the sponge
        exact: [sponge, cloth, rag, towel,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          fabric,                # synonym in fabric.n.01
          # material,              # rejected: 7 of its 129 uses in SemCor; synonym in fabric.n.01
          textile,               # synonym in fabric.n.01
          # shred,               # rejected on review: usually a scrap, not a cloth; synonym in rag.n.01
          # tag,                   # rejected: 0 of its 9 uses in SemCor; synonym in rag.n.01
          tag end,               # synonym in rag.n.01
          tatter,                # synonym in rag.n.01
        ]
        similar: [sponge.n.01, cloth.n.01, rag.n.01, towel.n.01]

  humans:
    kind: discrete
    noun: a person
    exact: [person, human, people, someone, somebody, user, me, my, myself,
      # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
      # individual,          # rejected on review: usually the adjective ('each individual step'); synonym in person.n.01
      mortal,                # synonym in person.n.01
      soul,                  # synonym in person.n.01
      homo,                  # synonym in homo.n.02
      human being,           # synonym in homo.n.02
      # man,                   # rejected: sense 4 of 11 of the noun; synonym in homo.n.02
    ]
    similar: [person.n.01, people.n.01, human.n.01]
    values:
      alex:
        label: Alex
        exact: [alex, me, my, myself, seated, sitting, user, operator,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          # individual,          # rejected on review: usually the adjective ('each individual step'); synonym in person.n.01
          mortal,                # synonym in person.n.01
          # person,                # rejected: already names humans; synonym in person.n.01
          # somebody,              # rejected: already names humans; synonym in person.n.01
          # someone,               # rejected: already names humans; synonym in person.n.01
          soul,                  # synonym in person.n.01
          # manipulator,         # rejected on review: in robotics a manipulator is the robot arm; synonym in operator.n.02
        ]
        similar: [person.n.01, user.n.01, operator.n.02]
      alex_head:
        label: Alex's head
        part_of: alex
        exact: [head, face, eyes, eye, nose,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          caput,                 # synonym in head.n.01
          human face,            # synonym in face.n.01
          oculus,                # synonym in eye.n.01
          optic,                 # synonym in eye.n.01
        ]
        similar: [head.n.01, face.n.01, eye.n.01]
      alex_hands:
        label: Alex's hands
        part_of: alex
        exact: [hand, hands, arm, arms, finger, fingers, wrist,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          manus,                 # synonym in hand.n.01
          mitt,                  # synonym in hand.n.01
          paw,                   # synonym in hand.n.01
        ]
        similar: [hand.n.01, arm.n.01, finger.n.01]
      sam:
        label: Sam
        exact: [sam, standing, visitor, guest, colleague, coworker,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          visitant,              # synonym in visitor.n.01
          invitee,               # synonym in guest.n.01
          co-worker,             # synonym in colleague.n.01
          fellow worker,         # synonym in colleague.n.01
          workfellow,            # synonym in colleague.n.01
        ]
        similar: [visitor.n.01, guest.n.01, colleague.n.01]
      child:
        label: the child
        exact: [child, kid, boy, girl, toddler, baby,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          # fry,                   # rejected: 0 of its 2 uses in SemCor; synonym in child.n.01
          # minor,               # rejected on review: usually the adjective ('a minor problem'); synonym in child.n.01
          # nestling,              # rejected: 0 of its 11 uses in SemCor; synonym in child.n.01
          nipper,                # synonym in child.n.01
          # shaver,              # rejected on review: usually a razor; synonym in child.n.01
          small fry,             # synonym in child.n.01
          tiddler,               # synonym in child.n.01
          tike,                  # synonym in child.n.01
          tyke,                  # synonym in child.n.01
          youngster,             # synonym in child.n.01
          babe,                  # synonym in baby.n.01
          infant,                # synonym in baby.n.01
        ]
        similar: [child.n.01, kid.n.01, baby.n.01]

  robots:
    kind: discrete
    noun: a part of the robot
    exact: [robot, sawyer, machine, arm,
      # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
      automaton,             # synonym in automaton.n.02
      golem,                 # synonym in automaton.n.02
    ]
    similar: [robot.n.01, machine.n.01, automaton.n.02]
    values:
      arm:
        label: the robot arm
        exact: [robot, arm, sawyer, you, yourself, itself, machine,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          automaton,             # synonym in automaton.n.02
          golem,                 # synonym in automaton.n.02
        ]
        similar: [robot.n.01, arm.n.01, machine.n.01]
      gripper:
        label: the robot's gripper
        part_of: arm
        exact: [gripper, hand, claw, fingers, grip, grasp,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          manus,                 # synonym in hand.n.01
          mitt,                  # synonym in hand.n.01
          paw,                   # synonym in hand.n.01
          clamp,                 # synonym in clamp.n.01
          # clinch,                # rejected: sense 4 of 5 of the noun; synonym in clamp.n.01
        ]
        similar: [hand.n.01, claw.n.01, clamp.n.01]
      elbow:
        label: the robot's elbow
        part_of: arm
        exact: [elbow, joint, link,
          # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
          articulatio cubiti,    # synonym in elbow.n.01
          cubital joint,         # synonym in elbow.n.01
          cubitus,               # synonym in elbow.n.01
          elbow joint,           # synonym in elbow.n.01
          # human elbow,         # rejected on review: the robot's elbow is not a human one; synonym in elbow.n.01
          articulatio,           # synonym in joint.n.01
          # articulation,          # rejected: sense 4 of 5 of the noun; synonym in joint.n.01
        ]
        similar: [elbow.n.01, joint.n.01]

  distance:
    kind: lifted
    noun: a distance
    unit: m
    phrase: some distance
    exact: [distance, far, farther, further, close, closer, near, nearer, away, space, gap, clearance, approach, proximity, cm, centimeter, centimetre, meter, metre, inch, foot, feet,
      # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
      distant,               # attribute of distance.n.01 (distant.a.01)
      nigh,                  # attribute of distance.n.01 (near.a.01)
      closeness,             # derivation of near.a.01 (nearness.n.01)
      nearness,              # derivation of near.a.01 (nearness.n.01)
      adjacent,              # similar to near.a.01 (adjacent.s.03)
      # hot,                   # rejected: sense 18 of 21 of the adjective; similar to near.a.01 (hot.s.16)
      nearby,                # similar to near.a.01 (nearby.s.01)
      # warm,                  # rejected: sense 10 of 10 of the adjective; similar to near.a.01 (warm.s.07)
      farness,               # derivation of far.a.01 (farness.n.01)
      # cold,                  # rejected: sense 12 of 13 of the adjective; similar to far.a.01 (cold.s.10)
      remote,                # similar to far.a.01 (distant.s.02)
      # removed,               # rejected: 0 of its 204 uses in SemCor; similar to far.a.01 (distant.s.02)
      far-off,               # similar to far.a.01 (faraway.s.01)
      faraway,               # similar to far.a.01 (faraway.s.01)
      farthermost,           # similar to far.a.01 (farthermost.s.01)
      # farthest,              # rejected: 0 of its 1 uses in SemCor; similar to far.a.01 (farthermost.s.01)
      furthermost,           # similar to far.a.01 (farthermost.s.01)
      furthest,              # similar to far.a.01 (farthermost.s.01)
      # utmost,                # rejected: 0 of its 5 uses in SemCor; similar to far.a.01 (farthermost.s.01)
      uttermost,             # similar to far.a.01 (farthermost.s.01)
      off the beaten track,  # similar to far.a.01 (off_the_beaten_track.s.01)
      # out-of-the-way,        # rejected: 0 of its 1 uses in SemCor; similar to far.a.01 (off_the_beaten_track.s.01)
      outlying,              # similar to far.a.01 (outlying.s.01)
      propinquity,           # synonym in proximity.n.01
      proximal,              # derivation of proximity.n.01 (proximal.a.01)
      # next,                # rejected on review: usually 'following' ('next time'); similar to close.a.01 (adjacent.s.01)
      side by side,          # similar to close.a.01 (adjacent.s.01)
      # ambient,             # rejected on review: about surroundings ('ambient light'), not a distance; similar to close.a.01 (ambient.s.01)
      adpressed,             # similar to close.a.01 (appressed.s.01)
      appressed,             # similar to close.a.01 (appressed.s.01)
      # approximate,           # rejected: 0 of its 10 uses in SemCor; similar to close.a.01 (approximate.s.03)
      close together,        # similar to close.a.01 (approximate.s.03)
      # at hand,             # rejected on review: usually 'the task at hand'; similar to close.a.01 (at_hand.s.01)
      close at hand,         # similar to close.a.01 (at_hand.s.01)
      # imminent,            # rejected on review: about time; similar to close.a.01 (at_hand.s.02)
      # impendent,           # rejected on review: about time; similar to close.a.01 (at_hand.s.02)
      # impending,           # rejected on review: about time; similar to close.a.01 (at_hand.s.02)
      close-hauled,          # similar to close.a.01 (close-hauled.s.01)
      close-set,             # similar to close.a.01 (close-set.s.01)
      contiguous,            # similar to close.a.01 (contiguous.s.01)
      # immediate,           # rejected on review: usually about time; similar to close.a.01 (contiguous.s.01)
      # circumferent,        # rejected on review: not a distance; similar to close.a.01 (encompassing.s.02)
      # encompassing,          # rejected: 0 of its 8 uses in SemCor; similar to close.a.01 (encompassing.s.02)
      # surrounding,         # rejected on review: 'the surrounding things' is not a distance; similar to close.a.01 (encompassing.s.02)
      # enveloping,          # rejected on review: not a distance; similar to close.a.01 (enveloping.s.01)
      # hand-to-hand,        # rejected on review: usually combat, and it would swallow 'hand'; similar to close.a.01 (hand-to-hand.s.01)
      # juxtaposed,            # rejected: 0 of its 4 uses in SemCor; similar to close.a.01 (juxtaposed.s.01)
      # nestled,               # rejected: 0 of its 10 uses in SemCor; similar to close.a.01 (nestled.s.01)
      snuggled,              # similar to close.a.01 (nestled.s.01)
      # proximate,             # rejected: 0 of its 2 uses in SemCor; similar to close.a.01 (proximate.s.01)
      # scalelike,           # rejected on review: a botanical shape; similar to close.a.01 (scalelike.s.01)
      # walk-to,             # rejected on review: not said of a robot's distance; similar to close.a.01 (walk-to.s.01)
      # walking,               # rejected: 1 of its 404 uses in SemCor; similar to close.a.01 (walk-to.s.01)
      closely,               # adverb of close.a.01 (closely.r.01)
      shoulder-to-shoulder,  # adverb of close.a.01 (shoulder-to-shoulder.r.01)
      # clear,                 # rejected: sense 9 of 24 of the verb; derivation of clearance.n.01 (clear.v.09)
      elbow room,            # synonym in room.n.02
      # room,                  # rejected: 10 of its 130 uses in SemCor; synonym in room.n.02
      # way,                   # rejected: sense 8 of 12 of the noun; synonym in room.n.02
      roomy,                 # derivation of room.n.02 (roomy.s.01)
      come near,             # synonym in approach.v.01
      # come on,             # rejected on review: usually an interjection ('come on!'); synonym in approach.v.01
      draw close,            # accepted on review (a distance); synonym in approach.v.01
      draw near,             # synonym in approach.v.01
      # go up,               # rejected on review: usually 'rise'; synonym in approach.v.01
      # approachable,          # rejected: 0 of its 1 uses in SemCor; derivation of approach.v.01 (approachable.s.02)
      keep one's distance,   # synonym in stand_back.v.01
      keep one's eyes off,   # synonym in stand_back.v.01
      keep one's hands off,  # synonym in stand_back.v.01
      stand back,            # synonym in stand_back.v.01
      stay away,             # synonym in stand_back.v.01
      keep away,             # synonym in keep_away.v.01
      # back down,           # rejected on review: usually 'concede'; synonym in back_up.v.02
      back off,              # synonym in back_up.v.02
      back up,               # synonym in back_up.v.02
      # backdown,            # rejected on review: usually a concession; derivation of back_up.v.02 (withdrawal.n.01)
      at arm's length,       # synonym in at_arm's_length.r.01
      arm's length,          # synonym in arm's_length.n.01
      keep clear,            # by hand: a set phrase WordNet lacks
      crowd,                 # by hand: WordNet has no distance sense of it ('crowding me')
    ]
    similar: [distance.n.01, near.a.01, far.a.01, proximity.n.01, space.n.02, close.a.01, clearance.n.01,
              room.n.02, approach.v.01, stand_back.v.01, keep_away.v.01, back_up.v.02, distance.v.01,
              "at_arm's_length.r.01", "arm's_length.n.01"]
  angle:
    kind: lifted
    noun: an angle
    unit: deg
    phrase: some angle
    exact: [angle, tilt, tilted, upright, vertical, level, straight, flat, degree, degrees, tip, tipped, spill, spilled, spilt, lean,
      # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
      angular,               # derivation of angle.n.01 (angular.a.01)
      angulate,              # derivation of angle.n.01 (angular.a.02)
      inclination,           # accepted on review (its other senses (a tendency) do not fit a robot moving a cup); synonym in tilt.n.04
      # list,                  # rejected: 1 of its 107 uses in SemCor; synonym in tilt.n.04
      incline,               # derivation of tilt.n.04 (slope.v.01)
      orientation,           # accepted on review (its other senses (a briefing, beliefs) do not fit); synonym in orientation.n.03
      horizontal,            # attribute of orientation.n.03 (horizontal.a.01)
      # inclined,              # rejected: 0 of its 18 uses in SemCor; attribute of orientation.n.03 (inclined.a.02)
      perpendicular,         # attribute of orientation.n.03 (vertical.a.01)
      unsloped,              # synonym in upright.s.01
      uprightness,           # derivation of upright.s.01 (verticality.n.01)
      uprightly,             # adverb of upright.s.01 (uprightly.r.02)
      perpendicularity,      # derivation of vertical.a.01 (orthogonality.n.01)
      verticality,           # derivation of vertical.a.01 (verticality.n.01)
      verticalness,          # derivation of vertical.a.01 (verticality.n.01)
      # plumb,                 # rejected: 0 of its 3 uses in SemCor; similar to vertical.a.01 (plumb.s.01)
      upended,               # similar to vertical.a.01 (upended.s.01)
      vertically,            # adverb of vertical.a.01 (vertically.r.01)
      # plane,               # rejected on review: usually an aeroplane; synonym in flat.s.01
      flatness,              # derivation of flat.s.01 (two-dimensionality.n.01)
      planeness,             # derivation of flat.s.01 (two-dimensionality.n.01)
      # even,                  # rejected: 2 of its 422 uses in SemCor; similar to flat.s.01 (even.a.03)
      slant,                 # synonym in lean.v.01
      # tipper,                # rejected: names a thing, not the quantity; derivation of tip.v.01 (dump_truck.n.01)
      overturn,              # synonym in overturn.v.01
      tip over,              # synonym in overturn.v.01
      tump over,             # synonym in overturn.v.01
      # turn over,           # rejected on review: often 'hand over' ('turn it over to me'); verb group of overturn.v.01 (overturn.v.02)
      # turnover,              # rejected: sense 4 of 4 of the noun; derivation of overturn.v.01 (upset.n.05)
      # bowl over,           # rejected on review: usually 'astonish', and it would swallow 'bowl' (an object here); verb group of overturn.v.01 (overturn.v.02)
      knock over,            # verb group of overturn.v.01 (overturn.v.02)
      # upset,                 # rejected: sense 4 of 6 of the verb; verb group of overturn.v.01 (overturn.v.02)
      flip,                  # accepted on review (tossing and switching do not fit a robot carrying a cup; turning it over does); synonym in flip.v.08
      flip over,             # synonym in flip.v.08
      inverted,              # synonym in inverted.s.01
      upside-down,           # synonym in inverted.s.01
      # turned,                # rejected: 5 of its 535 uses in SemCor; similar to inverted.s.01 (turned.a.01)
      askew,                 # synonym in askew.s.01
      awry,                  # synonym in askew.s.01
      cockeyed,              # synonym in askew.s.01
      lopsided,              # synonym in askew.s.01
      skew-whiff,            # synonym in askew.s.01
      wonky,                 # synonym in askew.s.01
      lopsidedness,          # derivation of askew.s.01 (lopsidedness.n.01)
      crooked,               # similar to askew.s.01 (crooked.a.01)
      lopsidedly,            # adverb of askew.s.01 (lopsidedly.r.01)
      aslant,                # synonym in aslant.s.01
      aslope,                # synonym in aslant.s.01
      diagonal,              # accepted on review (said of a held cup it is the slant); synonym in aslant.s.01
      slanted,               # synonym in aslant.s.01
      slanting,              # synonym in aslant.s.01
      sloped,                # accepted on review (said of a held cup it is the slant); synonym in aslant.s.01
      sloping,               # accepted on review (said of a held cup it is the slant); synonym in aslant.s.01
      slantingly,            # adverb of aslant.s.01 (slantingly.r.01)
      slopingly,             # adverb of aslant.s.01 (slantingly.r.01)
      circumvolve,           # synonym in rotate.v.04
      rotate,                # verb group of rotate.v.04 (revolve.v.01)
      circumvolution,        # derivation of rotate.v.04 (circumvolution.n.01)
      rotation,              # derivation of rotate.v.04 (rotation.n.01)
      rotatory,              # derivation of rotate.v.04 (rotatory.a.01)
      # go around,             # rejected: sense 4 of 5 of the verb; verb group of rotate.v.04 (revolve.v.01)
      revolve,               # verb group of rotate.v.04 (revolve.v.01)
      slop,                  # synonym in spill.v.01
      # splatter,              # rejected: 0 of its 1 uses in SemCor; synonym in spill.v.01
      # spiller,               # rejected: names a person, not the quantity; derivation of spill.v.01 (shedder.n.01)
      spillage,              # derivation of spill.v.01 (spill.n.03)
      # run out,               # rejected: sense 5 of 8 of the verb; verb group of spill.v.01 (spill.v.02)
      disgorge,              # verb group of spill.v.01 (spill.v.03)
      # shed,                  # rejected: 0 of its 9 uses in SemCor; verb group of spill.v.01 (spill.v.03)
      wrong side up,         # by hand: a set phrase WordNet lacks
      right side up,         # by hand: a set phrase WordNet lacks
    ]
    similar: [angle.n.01, tilt.n.04, orientation.n.03, upright.s.01, vertical.a.01, level.a.01, lean.v.01,
              tip.v.01, overturn.v.01, flip.v.08, inverted.s.01, askew.s.01, aslant.s.01, rotate.v.04,
              spill.v.01]
  speed:
    kind: lifted
    noun: a speed
    unit: m/s
    phrase: some speed
    exact: [speed, fast, faster, quick, quickly, slow, slower, slowly, velocity, rush, hurry, pace,
      # from WordNet by `parsec-tui words propose`, reviewed (see docs/DOMAIN_WORDS.md)
      speedy,                # derivation of speed.n.01 (rapid.s.02)
      fastness,              # derivation of fast.a.01 (speed.n.02)
      accelerated,           # accepted on review (a speed); similar to fast.a.01 (accelerated.s.01)
      alacritous,            # similar to fast.a.01 (alacritous.s.01)
      # blistering,            # rejected: 0 of its 6 uses in SemCor; similar to fast.a.01 (blistering.s.03)
      # hot,                   # rejected: sense 7 of 21 of the adjective; similar to fast.a.01 (blistering.s.03)
      # red-hot,               # rejected: sense 5 of 5 of the adjective; similar to fast.a.01 (blistering.s.03)
      double-quick,          # similar to fast.a.01 (double-quick.s.01)
      # express,               # rejected: 0 of its 112 uses in SemCor; similar to fast.a.01 (express.s.02)
      fast-breaking,         # similar to fast.a.01 (fast-breaking.s.01)
      fast-paced,            # similar to fast.a.01 (fast-paced.s.01)
      # fleet,               # rejected on review: usually the noun (ships); similar to fast.a.01 (fleet.s.01)
      swift,                 # similar to fast.a.01 (fleet.s.01)
      high-speed,            # similar to fast.a.01 (high-speed.s.01)
      high-velocity,         # similar to fast.a.01 (high-speed.s.01)
      scurrying,             # similar to fast.a.01 (hurrying.s.01)
      # immediate,             # rejected: sense 5 of 5 of the adjective; similar to fast.a.01 (immediate.s.04)
      # prompt,                # rejected: 0 of its 12 uses in SemCor; similar to fast.a.01 (immediate.s.04)
      # straightaway,          # rejected: 0 of its 2 uses in SemCor; similar to fast.a.01 (immediate.s.04)
      # instant,               # rejected: 2 of its 33 uses in SemCor; similar to fast.a.01 (instantaneous.s.01)
      instantaneous,         # similar to fast.a.01 (instantaneous.s.01)
      meteoric,              # similar to fast.a.01 (meteoric.s.01)
      rapid,                 # similar to fast.a.01 (rapid.s.01)
      # smart,                 # rejected: sense 6 of 7 of the adjective; similar to fast.a.01 (smart.s.05)
      # windy,                 # rejected: 0 of its 2 uses in SemCor; similar to fast.a.01 (windy.s.03)
      # winged,                # rejected: 0 of its 32 uses in SemCor; similar to fast.a.01 (winged.s.01)
      swiftness,             # attribute of fast.a.01 (speed.n.02)
      slowness,              # derivation of slow.a.01 (slowness.n.02)
      bumper-to-bumper,      # similar to slow.a.01 (bumper-to-bumper.s.01)
      dilatory,              # similar to slow.a.01 (dilatory.s.01)
      # laggard,               # rejected: 0 of its 1 uses in SemCor; similar to slow.a.01 (dilatory.s.01)
      pokey,                 # similar to slow.a.01 (dilatory.s.01)
      poky,                  # similar to slow.a.01 (dilatory.s.01)
      drawn-out,             # similar to slow.a.01 (drawn-out.s.02)
      # lazy,                # rejected on review: a character, not a speed; similar to slow.a.01 (lazy.s.01)
      # long-play,           # rejected on review: records; similar to slow.a.01 (long-play.s.01)
      # long-playing,        # rejected on review: records; similar to slow.a.01 (long-play.s.01)
      slow-moving,           # similar to slow.a.01 (slow-moving.s.01)
      sluggish,              # similar to slow.a.01 (sluggish.s.01)
      # sulky,                 # rejected: 0 of its 3 uses in SemCor; similar to slow.a.01 (sluggish.s.01)
      # quickness,             # rejected: 0 of its 1 uses in SemCor; derivation of quick.s.01 (celerity.n.01)
      speediness,            # derivation of quick.s.01 (celerity.n.01)
      speedily,              # adverb of quick.s.01 (quickly.r.01)
      decelerate,            # synonym in decelerate.v.01
      # retard,                # rejected: sense 4 of 4 of the verb; synonym in decelerate.v.01
      slow down,             # synonym in decelerate.v.01
      # slow up,               # rejected: 0 of its 1 uses in SemCor; synonym in decelerate.v.01
      deceleration,          # derivation of decelerate.v.01 (deceleration.n.01)
      retardation,           # derivation of decelerate.v.01 (deceleration.n.01)
      slowdown,              # derivation of decelerate.v.01 (slowdown.n.01)
      accelerate,            # antonym of decelerate.v.01 (accelerate.v.01)
      quicken,               # synonym in accelerate.v.01
      speed up,              # synonym in accelerate.v.01
      # quickening,            # rejected: 0 of its 7 uses in SemCor; derivation of accelerate.v.01 (acceleration.n.02)
      speedup,               # derivation of accelerate.v.01 (acceleration.n.02)
      accelerative,          # derivation of accelerate.v.01 (accelerative.s.01)
      acceleratory,          # derivation of accelerate.v.01 (accelerative.s.01)
      belt along,            # synonym in rush.v.01
      bucket along,          # synonym in rush.v.01
      cannonball along,      # synonym in rush.v.01
      hasten,                # synonym in rush.v.01
      hie,                   # synonym in rush.v.01
      hotfoot,               # synonym in rush.v.01
      pelt along,            # synonym in rush.v.01
      # race,                # rejected on review: usually the noun ('the human race'); synonym in rush.v.01
      rush along,            # synonym in rush.v.01
      step on it,            # synonym in rush.v.01
      # linger,                # rejected: sense 4 of 5 of the verb; antonym of rush.v.01 (linger.v.04)
      haste,                 # synonym in haste.n.02
    ]
    similar: [speed.n.01, fast.a.01, slow.a.01, velocity.n.01, quick.a.01, decelerate.v.01,
              accelerate.v.01, rush.v.01, haste.n.02]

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
    question: Should {0} be above {1} during {action}?
    render: keep {0} above {1} during {action}
    exact: [above, over, into, onto, top]
    similar: [above.r.02, over.r.04, top.n.01]
  - name: above
    params: [robots, objects]
    question: Should {0} be above {1} during {action}?
    render: keep {0} above {1} during {action}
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
    whole_bounds_parts: true
    question: Should I keep {0} away from {1}?
    followup: How far should {0} stay from {1}, at least?
    render: keep {0} at least {2} from {1}
    # a thing or the arm that hits a person came too close, as one that hits an object
    exact: [away, far, distance, close, near, clearance, hit, bump, knock]
    similar: [distance.n.01, far.a.01, near.a.01, collide.v.01]
  - name: min_distance
    params: [robots, humans, distance]
    whole_bounds_parts: true
    question: Should {0} stay away from {1}?
    followup: How far should {0} stay from {1}, at least?
    render: keep {0} at least {2} from {1}
    exact: [away, far, distance, close, near, clearance, hit, bump, knock]
    similar: [distance.n.01, far.a.01, near.a.01, collide.v.01]
  - name: min_distance
    params: [objects, objects, distance]
    symmetric: true
    whole_bounds_parts: true
    question: Should I keep {0} away from {1}?
    followup: How far apart should {0} and {1} stay, at least?
    render: keep {0} at least {2} from {1}
    exact: [away, far, distance, close, near, clearance, hit, bump, knock]
    similar: [distance.n.01, far.a.01, near.a.01, collide.v.01]
  - name: min_distance
    params: [robots, objects, distance]
    whole_bounds_parts: true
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
    point_motion: true
    render: move {0} no faster than {1}
    exact: [slow, slower, slowly, fast, speed, quick, gently, careful]
    similar: [slow.a.01, speed.n.01, fast.a.01]
  - name: max_speed
    params: [robots, speed]
    question: Should {0} move more slowly?
    followup: How fast may {0} move, at most?
    point_motion: true
    render: move {0} no faster than {1}
    exact: [slow, slower, slowly, fast, speed, quick, gently, careful]
    similar: [slow.a.01, speed.n.01, fast.a.01]
