"""Domain and scenario files: the shipped ones load; broken ones say field and line."""

from pathlib import Path

import pytest

from parsec_tui.core.domain import load_domain
from parsec_tui.core.tree import ParsecTree
from parsec_tui.scenario import load_scenario
from parsec_tui.yamlio import FileError

ROOT = Path(__file__).resolve().parents[2]


def test_kitchen_domain_is_a_real_search():
    domain = load_domain(ROOT / "scenarios/domains/kitchen.yaml")
    tree = ParsecTree.build(domain)
    assert len([t for t in domain.types.values() if t.lifted]) == 3
    assert len(domain.functions) >= 13
    assert len(tree.leaves) >= 400


@pytest.mark.parametrize("name", ["handoff", "pouring", "cleaning"])
def test_shipped_scenarios_load_with_an_intended_fix(name):
    scenario = load_scenario(ROOT / f"scenarios/{name}.yaml")
    assert scenario.intended and all(c.is_resolved(scenario.domain) for c in scenario.intended)


def _write(tmp_path, text, name="s.yaml"):
    (tmp_path / "domains").mkdir(exist_ok=True)
    (tmp_path / "domains/kitchen.yaml").write_text((ROOT / "scenarios/domains/kitchen.yaml").read_text())
    path = tmp_path / name
    path.write_text(text)
    return path


def test_unknown_constraint_names_field_and_line(tmp_path):
    path = _write(tmp_path, "name: x\ntitle: t\ndomain: domains/kitchen.yaml\nintended:\n"
                            "  - constraint: upright(teapot, angle)\n")
    with pytest.raises(FileError) as err:
        load_scenario(path)
    msg = str(err.value)
    assert "line 5" in msg and "intended[0].constraint" in msg and "teapot" in msg


def test_bad_unit_names_field_and_line(tmp_path):
    path = _write(tmp_path, "name: x\ntitle: t\ndomain: domains/kitchen.yaml\nintended:\n"
                            "  - constraint: upright(cup, angle)\n    values: {angle: 20 kg}\n")
    with pytest.raises(FileError, match=r"line 6.*intended\[0\]\.values\.angle"):
        load_scenario(path)


def test_unknown_field_and_bad_yaml(tmp_path):
    with pytest.raises(FileError, match="line 2.*unknown field 'titel'"):
        load_scenario(_write(tmp_path, "name: x\ntitel: t\n"))
    with pytest.raises(FileError, match="not valid YAML"):
        load_scenario(_write(tmp_path, "name: [x\n"))
    with pytest.raises(FileError, match="no such scenario file"):
        load_scenario(tmp_path / "missing.yaml")


def test_domain_errors_point_at_the_function(tmp_path):
    text = (ROOT / "scenarios/domains/kitchen.yaml").read_text().replace(
        "params: [objects, speed]", "params: [objects, sped]")
    path = tmp_path / "d.yaml"
    path.write_text(text)
    with pytest.raises(FileError, match=r"functions\[\d+\]\.params.*'sped' is not a type"):
        load_domain(path)


@pytest.mark.parametrize("loader, what", [
    ("parsec_tui.yamlio:load_yaml", "a YAML file"),
    ("parsec_tui.session.script:load_script", "a script file"),
    ("parsec_tui.evaluation.corpus:load_corpus", "an explanations file"),
])
def test_unreadable_person_files_name_the_line_or_the_problem(tmp_path, loader, what):
    # scenario/domain YAML, scripts and corpora share yamlio.read_text_file
    import importlib

    module, name = loader.split(":")
    load = getattr(importlib.import_module(module), name)
    latin1 = tmp_path / "latin1.txt"
    latin1.write_bytes(b"explain: ok\nanswer: caf\xe9\n")
    with pytest.raises(FileError, match="not UTF-8") as err:
        load(latin1)
    assert err.value.line == 2
    with pytest.raises(FileError, match=f"is a directory, not {what}"):
        load(tmp_path)


@pytest.mark.parametrize("bad, words", [
    ("Should I keep {0 upright?", "each brace closed"),  # str.format would raise ValueError
    ("Should I keep {} upright?", "may only use {0}..{1}"),  # auto-numbered field
    ("Should I keep {0:>10} upright?", "without a format"),  # a format spec on a label
])
def test_broken_templates_are_file_errors_not_crashes(tmp_path, bad, words):
    text = (ROOT / "scenarios/domains/kitchen.yaml").read_text()
    assert "question: Should I keep {0} upright?" in text
    path = tmp_path / "d.yaml"
    path.write_text(text.replace("question: Should I keep {0} upright?", f"question: {bad}", 1))
    with pytest.raises(FileError, match=r"functions\[0\]\.question") as err:
        load_domain(path)
    assert words in str(err.value) and ", line " in str(err.value)


@pytest.mark.parametrize("value", ["-20 deg", "0 deg", "0"])
def test_intended_value_must_be_positive(tmp_path, value):
    # a value the dialogue would refuse from a user made the simulated user crash it
    path = _write(tmp_path, "name: x\ntitle: t\ndomain: domains/kitchen.yaml\nintended:\n"
                            f"  - constraint: upright(cup, angle)\n    values: {{angle: {value}}}\n")
    with pytest.raises(FileError, match=r"line 6.*intended\[0\]\.values\.angle.*greater than zero"):
        load_scenario(path)


def test_an_intended_entry_with_a_field_it_does_not_take_is_refused_at_its_line(tmp_path):
    # `during:` belongs to an intent check; on an intended entry it was silently ignored
    path = _write(tmp_path, "name: x\ntitle: t\ndomain: domains/kitchen.yaml\nintended:\n"
                            "  - constraint: upright(cup, angle)\n    values: {angle: 20 deg}\n    during: action\n")
    with pytest.raises(FileError, match=r"line 7, field 'intended\[0\]\.during': unknown field 'during'"):
        load_scenario(path)


def test_yaml_tags_and_a_missing_domain_file_name_their_line(tmp_path):
    # a tag safe loading refuses was a yaml ConstructorError traceback
    with pytest.raises(FileError, match=r"line 2, field 'title': the YAML tag '!!python/object:os.system'"):
        load_scenario(_write(tmp_path, "name: x\ntitle: !!python/object:os.system t\n"))
    # a domain path that does not resolve points at the scenario's own 'domain' line
    with pytest.raises(FileError, match=r"s.yaml, line 3, field 'domain': no domain file at 'domains/kitchn.yaml'"):
        load_scenario(_write(tmp_path, "name: x\ntitle: t\ndomain: domains/kitchn.yaml\n"))


def test_a_scenario_kept_anywhere_names_a_shipped_domain_as_the_shipped_ones_do(tmp_path):
    # no domains/ beside it: 'domains/kitchen.yaml' is the shipped kitchen domain
    path = tmp_path / "mine.yaml"
    path.write_text("name: mine\ntitle: t\ndomain: domains/kitchen.yaml\nintended:\n"
                    "  - constraint: upright(cup, angle)\n    values: {angle: 20 deg}\n")
    assert load_scenario(path).domain.name == load_scenario(ROOT / "scenarios/handoff.yaml").domain.name
    # one beside it comes first
    _write(tmp_path, "")
    (tmp_path / "domains/kitchen.yaml").write_text(
        (ROOT / "scenarios/domains/kitchen.yaml").read_text().replace("name: kitchen-table", "name: my-kitchen", 1))
    assert load_scenario(path).domain.name == "my-kitchen"


@pytest.mark.parametrize("replacement, words", [
    ("part_of: alex_hands", "'alex_hands' is itself a part of 'alex'"),
    ("part_of: cup", "part_of must name another value of the same type"),
])
def test_part_of_names_a_whole_of_the_same_type(tmp_path, replacement, words):
    text = (ROOT / "scenarios/domains/kitchen.yaml").read_text()
    head = text.index("label: Alex's head")
    text = text[:head] + text[head:].replace("part_of: alex", replacement, 1)
    path = tmp_path / "d.yaml"
    path.write_text(text)
    with pytest.raises(FileError, match=r"alex_head\.part_of") as err:
        load_domain(path)
    assert words in str(err.value)


@pytest.mark.parametrize("value, words", [
    ("1e308 deg", "more than any angle that means something here (at most 180°)"),
    (".inf", "more than any angle"),
    ("400 degrees", "at most 180°"),
])
def test_an_intended_value_no_scene_can_mean_is_refused(tmp_path, value, words):
    path = _write(tmp_path, "name: x\ntitle: t\ndomain: domains/kitchen.yaml\nintended:\n"
                            f"  - constraint: upright(cup, angle)\n    values: {{angle: {value}}}\n")
    with pytest.raises(FileError, match=r"line 6.*intended\[0\]\.values\.angle.*cannot be meant") as err:
        load_scenario(path)
    assert words in str(err.value)


@pytest.mark.parametrize("title", ["", "''", "null"])
def test_a_required_field_cannot_be_empty(tmp_path, title):
    path = _write(tmp_path, f"name: x\ntitle: {title}\ndomain: domains/kitchen.yaml\n")
    with pytest.raises(FileError, match=r"line 2, field 'title': 'title' is empty"):
        load_scenario(path)


def _domain_edit(tmp_path, old, new):
    text = (ROOT / "scenarios/domains/kitchen.yaml").read_text()
    assert old in text
    (tmp_path / "domains").mkdir(exist_ok=True)
    (tmp_path / "domains/kitchen.yaml").write_text(text.replace(old, new, 1))
    path = tmp_path / "s.yaml"
    path.write_text("name: x\ntitle: t\ndomain: domains/kitchen.yaml\n")
    return path


@pytest.mark.parametrize("old, new, field, words", [
    # bool("false") is True: a quoted false used to make the function symmetric
    ("  - name: min_distance\n    params: [objects, objects, distance]\n    symmetric: true",
     "  - name: min_distance\n    params: [objects, objects, distance]\n    symmetric: \"false\"",
     "functions[8].symmetric", "expected true or false, got 'false'"),
    # a family the planner has no encoding for was only found after a whole dialogue
    ("  - name: upright\n    params: [objects, angle]", "  - name: levitate\n    params: [objects, angle]",
     "functions[0].name", "the planner has no predicate 'levitate'; the families it can plan with are upright,"),
    ("  - name: upright\n    params: [objects, angle]", "  - name: upright\n    params: []",
     "functions[0].params", "one or more parameter types"),
    ("    unit: deg\n", "    unit: deg\n    max: -5\n", "types.angle.max", "expected a positive number in deg"),
    ("    point_motion: true\n", "    point_motion: fast\n", "functions[11].point_motion",
     "expected true or false, got 'fast'"),
    ("    whole_bounds_parts: true\n", "    whole_bounds_parts: 1\n", "functions[6].whole_bounds_parts",
     "expected true or false"),
])
def test_domain_functions_and_types_are_checked_at_load(tmp_path, old, new, field, words):
    with pytest.raises(FileError) as err:
        load_scenario(_domain_edit(tmp_path, old, new))
    assert f"field '{field}'" in str(err.value) and words in str(err.value) and ", line " in str(err.value)


def test_a_domain_may_set_the_largest_plausible_value_of_a_quantity(tmp_path):
    path = _domain_edit(tmp_path, "    unit: m\n", "    unit: m\n    max: 50\n")
    distance = load_scenario(path).domain.types["distance"]
    assert distance.implausible(20.0) is None  # a 20 m distance is fine in a 50 m domain
    assert "at most 50.00 m" in distance.implausible(60.0)
    assert load_scenario("handoff").domain.types["distance"].implausible(20.0)


def test_the_planner_encodes_exactly_the_families_a_domain_may_name():
    from parsec_tui.core.domain import PREDICATE_FAMILIES
    from parsec_tui.planning.constraints import FAMILIES

    assert set(FAMILIES) == set(PREDICATE_FAMILIES)


def test_questions_name_each_scenario_s_own_main_motion(tmp_path):
    # one kitchen domain serves pouring and carrying: "while I pour" was asked of a carry
    pouring, carrying = load_scenario(ROOT / "scenarios/pouring.yaml"), load_scenario(ROOT / "scenarios/soup_low.yaml")
    above = "above(cup, bowl)"
    assert pouring.domain.constraint(above).question(pouring.domain) == "Should the cup be above the bowl during the pour?"
    assert carrying.domain.constraint(above).render(carrying.domain) == "keep the cup above the bowl during the carry"
    # skill.action_name overrides the kind's name; an unknown kind is "the motion"
    text = (ROOT / "scenarios/over_laptop.yaml").read_text()
    assert "  kind: move\n" in text
    named = tmp_path / "named.yaml"
    named.write_text(text.replace("  kind: move\n", "  kind: move\n  action_name: the  carry across\n", 1)
                     .replace("domains/kitchen.yaml", str(ROOT / "scenarios/domains/kitchen.yaml")))
    s = load_scenario(named)
    assert s.domain.constraint(above).question(s.domain) == "Should the cup be above the bowl during the carry across?"
    other = tmp_path / "other.yaml"
    other.write_text(named.read_text().replace("  kind: move\n  action_name: the  carry across\n", "  kind: sweep\n"))
    assert load_scenario(other).domain.action == "the motion"
    empty = tmp_path / "empty.yaml"
    empty.write_text(named.read_text().replace("action_name: the  carry across", "action_name: ''"))
    with pytest.raises(FileError, match=r"line \d+, field 'skill.action_name'"):
        load_scenario(empty)


def test_templates_may_name_the_action_but_no_other_field(tmp_path):
    text = (ROOT / "scenarios/domains/kitchen.yaml").read_text()
    path = tmp_path / "d.yaml"
    path.write_text(text.replace("question: Should I keep {0} upright?", "question: Should I keep {0} upright during {action}?", 1))
    domain = load_domain(path)
    assert domain.constraint("upright(cup, angle)").question(domain) == "Should I keep the cup upright during the motion?"
    path.write_text(text.replace("question: Should I keep {0} upright?", "question: Should I keep {0} upright {when}?", 1))
    with pytest.raises(FileError, match=r"functions\[0\]\.question.*\{action\}"):
        load_domain(path)


def test_a_symmetric_constraint_written_in_either_order_is_the_trees_one_leaf(tmp_path):
    """max_distance is symmetric: the tree keeps one leaf per pair, in the domain's value
    order. An intended fix written the other way round matched no leaf, so check called it
    'no candidate', the simulated user refused the leaf it meant, and eval never found it."""
    path = tmp_path / "wipe.yaml"
    path.write_text("name: wipe\ntitle: t\ndomain: domains/kitchen.yaml\nintended:\n"
                    "  - constraint: max_distance(sponge, table, distance)\n    values: {distance: 11 cm}\n")
    scenario = load_scenario(path)
    leaves = {leaf.constraint.key for leaf in ParsecTree.build(scenario.domain).leaves}
    (intended,) = scenario.intended
    assert intended.key == "max_distance(table, sponge, distance)" and intended.key in leaves
    assert scenario.domain.constraint("max_distance(table, sponge, distance)").key == intended.key
    # an asymmetric one keeps its order
    assert scenario.domain.constraint("min_distance(arm, sam, distance)").args == ("arm", "sam", "distance")


def test_a_symmetric_constraint_names_the_held_thing_first_in_its_words_only(tmp_path):
    """'keep the table within 10 cm of the sponge' read oddly to a docs-only author: the
    thing that moves, the scene's held sponge, comes first in the words, while the leaf (its
    key, its argument order, what questions and answers match) stays the domain's."""
    path = tmp_path / "wipe.yaml"
    path.write_text("name: wipe\ntitle: t\ndomain: domains/kitchen.yaml\nintended:\n"
                    "  - constraint: max_distance(sponge, table, distance)\n    values: {distance: 10 cm}\n"
                    "scene:\n  held: {object: sponge, model: sponge.sdf}\n")
    scenario = load_scenario(path)
    domain = scenario.domain
    (intended,) = scenario.intended
    assert intended.key == "max_distance(table, sponge, distance)"
    assert intended.render(domain) == "keep the sponge within 10 cm of the table"
    assert intended.question(domain) == "Should I keep the sponge close to the table?"
    assert intended.followup(domain) == "How close should the sponge stay to the table, at most?"
    # the other things of a symmetric predicate, and asymmetric ones, keep the domain's order
    assert domain.constraint("min_distance(plate, bottle, distance)").render(domain).startswith("keep the plate")
    arm = domain.constraint("min_distance(arm, sam, distance)")
    assert arm.args == ("arm", "sam", "distance") and arm.question(domain).startswith("Should the robot arm")


def test_the_files_a_domain_extends_are_read_once_per_version_of_each(tmp_path, monkeypatch):
    """The caches' keys ask which files decide a domain at every look-up; the kitchen
    domain took ~80 ms to parse for its ``extends`` each time. A file is parsed again only
    once it changed, and then its new ``extends`` is followed."""
    import os

    from parsec_tui.core import domain as domain_module

    base, other, child = tmp_path / "base.yaml", tmp_path / "other.yaml", tmp_path / "child.yaml"
    base.write_text("name: base\n")
    other.write_text("name: other\n")
    child.write_text("extends: base.yaml\n")
    parsed = []
    real = domain_module.load_yaml
    monkeypatch.setattr(domain_module, "load_yaml", lambda path: parsed.append(Path(path).name) or real(path))
    assert domain_module.domain_files(child) == [child, base]
    assert domain_module.domain_files(child) == [child, base]
    assert parsed == ["child.yaml", "base.yaml"]  # the second time from memory
    child.write_text("extends: other.yaml\n")
    stat = child.stat()
    os.utime(child, ns=(stat.st_atime_ns, stat.st_mtime_ns + 1_000_000))  # a new version, whatever the clock
    assert domain_module.domain_files(child) == [child, other]
    assert parsed == ["child.yaml", "base.yaml", "child.yaml", "other.yaml"]


def test_a_domain_kept_outside_the_project_extends_the_shipped_kitchen_by_its_name(tmp_path):
    """A docs-only author kept their scenarios outside the repo and could not tell how
    ``extends: kitchen.yaml`` would be found: beside the file first, else the shipped one
    (as a scenario's ``domain:`` is), and a name found nowhere says both places."""
    from parsec_tui.core.domain import domain_files

    mine = tmp_path / "laundry.yaml"
    mine.write_text("extends: kitchen.yaml\nadd_values:\n  objects:\n    tub:\n"
                    "      label: the tub\n      exact: [tub]\n      similar: [tub.n.02]\n")
    domain = load_domain(mine)
    assert "tub" in domain.values and "cup" in domain.values
    assert domain_files(mine) == [mine, ROOT / "scenarios/domains/kitchen.yaml"]
    (tmp_path / "kitchen.yaml").write_text("name: mine\n")  # one beside it comes first
    assert domain_files(mine)[1] == tmp_path / "kitchen.yaml"
    mine.write_text("extends: nowhere.yaml\n")
    with pytest.raises(FileError) as error:
        load_domain(mine)
    assert "beside this file" in str(error.value) and "the shipped domains" in str(error.value)
