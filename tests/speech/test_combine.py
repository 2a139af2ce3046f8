"""Combining two readings of an explanation: the other reading's scene word wins only where
the primary heard a word that is not one of the scene's."""

from __future__ import annotations

from parsec_tui.speech.combine import align, combine

SCENE = {"cup", "upright", "bowl", "alex", "gripper", "laptop"}


def test_alignment_pairs_words_and_marks_gaps():
    assert align("keep the car up".split(), "keep car upright".split()) == [
        ("keep", "keep"), ("the", None), ("car", "car"), ("up", "upright")]


def test_a_scene_word_replaces_a_non_scene_word():
    assert combine("keep the car upright", "keep the cup upright", SCENE) == "keep the cup upright"
    assert combine("stay away from the reaper", "stay away from the gripper", SCENE) == "stay away from the gripper"


def test_the_primary_is_kept_otherwise():
    # the other's word is no scene word, or the primary's already is one
    assert combine("keep the cup upright", "keep the cap upright", SCENE) == "keep the cup upright"
    assert combine("pour into the bowl", "pour into the cup", SCENE) == "pour into the bowl"
    assert combine("keep it level", "", SCENE) == "keep it level"


def test_words_only_the_other_heard_are_added_only_when_asked():
    assert combine("keep upright", "keep cup upright", SCENE) == "keep upright"
    assert combine("keep upright", "keep cup upright", SCENE, insert=True) == "keep cup upright"
