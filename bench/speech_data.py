"""Held-out benchmark utterances: never used to build the LM (corpus.py generates those).

Written by hand as a person would explain a failed kitchen-table skill. Caveat: the same
person later added phrasings to corpus.py after seeing these, so the benchmark's primary
explanation set is data/heldout/ (written by another helper); this one is reported second.
Content words (the recall reference) are the words outside STOP_WORDS; answers carry
their meaning.
"""

from __future__ import annotations

EXPLANATIONS = [
    "the cup must not tip over when you hand it to me",
    "you are spilling the coffee keep the mug straight",
    "please do not swing the arm so close to my head",
    "the robot should slow down when the child is near",
    "stop hitting the laptop with the gripper",
    "hold the glass level the water is going everywhere",
    "pour the tea over the bowl not next to it",
    "your elbow nearly knocked the vase off the table",
    "move the bottle slowly it is full of water",
    "keep your gripper away from my fingers",
    "sam is standing right there so keep your distance",
    "the plate has to stay above the table",
    "do not come closer than thirty centimetres to alex",
    "the mug tilted far too much and the drink spilled",
    "you were way too fast near the baby",
    "keep the sponge away from the keyboard",
    "the arm came within ten centimetres of my face",
    "put the cup into the bowl without tipping it",
    "do not let the phone hit the book",
    "you moved the jug much too quickly",
    "keep the robot arm vertical while you pour",
    "the kid was scared because you came so near",
    "the bowl should be under the bottle while pouring",
    "keep at least half a metre between the robot and sam",
    "the flask is leaning keep it upright",
    "hands off the laptop please",
    "slow the arm down next to the guest",
    "the water spilled on the desk because you tilted the glass",
    "keep the vase and the plate apart",
    "you bumped my hand with the elbow",
    "please stay a foot away from the toddler",
    "tilt the cup no more than fifteen degrees",
    "the gripper should stay over the bowl",
    "do not rush when you carry the coffee",
    "keep the phone close to the laptop",
    "the screen got hit by your arm",
]

# (spoken answer, question kind, meaning): meaning is "yes" / "no" / "unsure" or (value, unit)
ANSWERS = [
    ("yes", "yes_no", "yes"),
    ("yeah", "yes_no", "yes"),
    ("no", "yes_no", "no"),
    ("nope", "yes_no", "no"),
    ("not sure", "yes_no", "unsure"),
    ("yes please", "yes_no", "yes"),
    ("thirty centimetres", "value", (30, "centimetres")),
    ("a foot", "value", (1, "foot")),
    ("fifteen degrees", "value", (15, "degrees")),
    ("twenty five centimetres", "value", (25, "centimetres")),
    ("half a metre", "value", (0.5, "metres")),
    ("ten degrees", "value", (10, "degrees")),
    ("forty centimetres", "value", (40, "centimetres")),
    ("five centimetres per second", "value", (5, "centimetres per second")),
]

# Held out: other phrasings and voices, never used to choose a grammar or setting
HELD_ANSWERS = [
    ("yep", "yes_no", "yes"), ("no thanks", "yes_no", "no"), ("i don't know", "yes_no", "unsure"),
    ("correct", "yes_no", "yes"),
    ("twelve centimetres", "value", (12, "centimetres")), ("two feet", "value", (2, "feet")),
    ("sixty degrees", "value", (60, "degrees")), ("three inches", "value", (3, "inches")),
    ("about twenty degrees", "value", (20, "degrees")),
    ("ten centimetres per second", "value", (10, "centimetres per second")),
    ("eighty centimetres", "value", (80, "centimetres")), ("forty five degrees", "value", (45, "degrees")),
    ("one metre", "value", (1, "metres")), ("not sure", "value", "unsure"),
]
HELD_VOICES = [("en-gb-scotland", 145), ("en-us-nyc", 155), ("en-us+f2", 140), ("en-gb-x-gbclan", 175)]

# (espeak-ng voice, words per minute): several voices and speeds
VOICES = [("en-us", 150), ("en-gb", 135), ("en-us+f3", 170), ("en-gb-x-rp", 160),
          ("en-us+m3", 130), ("en-029", 150)]

# words that never count as content (function words, pronouns, fillers)
STOP_WORDS = set("""a an the to of and or not no do does don't is are was were be been it its
it's my me i you your yours he she his her him we us our they them their this that these those
there here so too very way much far please must should would could can will let has have had
when while with without without on in at by for from as than then because just right off up
down into onto over under get got going gone come came put keep stop make move hold""".split())

# A second held-out set, written before the answer changes of the n-best/confirmation work
# (docs/SPEECH.md): new phrasings and voices, so a mechanism chosen on the two sets above
# can be checked on answers it never saw.
HELD2_ANSWERS = [
    ("absolutely", "yes_no", "yes"), ("nah", "yes_no", "no"), ("i think so", "yes_no", "yes"),
    ("no idea", "yes_no", "unsure"), ("that's right", "yes_no", "yes"), ("definitely not", "yes_no", "no"),
    ("eight centimetres", "value", (8, "centimetres")), ("thirty five degrees", "value", (35, "degrees")),
    ("one foot", "value", (1, "foot")), ("four inches", "value", (4, "inches")),
    ("fifty centimetres", "value", (50, "centimetres")),
    ("twenty centimetres per second", "value", (20, "centimetres per second")),
    ("seventy degrees", "value", (70, "degrees")), ("two metres", "value", (2, "metres")),
    ("about fifteen centimetres", "value", (15, "centimetres")), ("no idea", "value", "unsure"),
]
HELD2_VOICES = [("en-gb-x-gbcwmd", 150), ("en-us+m5", 165), ("en-gb+f4", 145), ("en-us+klatt2", 140)]
