"""eig-multi's two-fix reading of a sentence said in pieces: a further clause that names
every thing a relation relates asks for it, with no relation word of the domain ("put the
bowl on the plate"), so a pair with that relation is a reading. Sentences here are written
for the tests, not taken from any corpus."""

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.methods.eig import _PosteriorMethod

from tests.core.test_bayesian_questioner import FakeGrounding, kitchen  # noqa: F401 - the fixture

# the failed run: the arm came close to Sam and to the plate, the bowl was set down beside the
# plate, close to it (above broken, and a distance of the bowl from the plate)
BROKE = {"above(bowl, plate)", "min_distance(bowl, plate, distance)", "min_distance(arm, sam, distance)",
         "min_distance(arm, plate, distance)"}
TEXT = ("you bumped Sam with the arm and the bowl missed the plate, set the bowl down on the plate "
        "and keep the arm away from him")


def _pairs(kitchen, monkeypatch, text=TEXT):
    """The whole reading of ``text``'s first round: {pair of keys: log score}."""
    _, tree, scorer = kitchen
    seen = []
    whole_reading = _PosteriorMethod._whole_reading

    def spy(self, state, model, *args):
        reading = whole_reading(self, state, model, *args)
        seen.append((model, reading))
        return reading

    monkeypatch.setattr(_PosteriorMethod, "_whole_reading", spy)
    Dialogue(tree, scorer, text, "eig-multi", seed=0, grounding=FakeGrounding(BROKE, BROKE))
    model, reading = seen[0]
    assert reading is not None
    keys = [c.key for c in model.constraints]
    return {frozenset((keys[i], keys[j])): score for (i, j), score in reading.pairs.items()}


def test_a_clause_that_names_both_things_of_a_relation_asks_for_it(kitchen, monkeypatch):
    # "the bowl missed the plate, set the bowl down on the plate" names no relation word ("on"
    # is no word of above), yet asks for something of the bowl and the plate beside the arm
    # kept from Sam
    pairs = _pairs(kitchen, monkeypatch)
    assert frozenset(("above(bowl, plate)", "min_distance(arm, sam, distance)")) in pairs
