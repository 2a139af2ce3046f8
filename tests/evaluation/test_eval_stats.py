"""Statistics on tiny tables whose answers are known in closed form or from tables."""

import math

import pytest

from parsec_tui.evaluation.stats import one_way_anova, tukey_hsd, verdict

# Means 2, 5, 8; every group has sum of squares 2. SSB = 54, SSW = 6, df = (2, 6):
# F = (54/2) / (6/6) = 27, and for F(2, n) the tail is (1 + 2F/n)^(-n/2) = 10^-3.
STEPS = {"nlp": [7, 8, 9], "tree": [4, 5, 6], "tree-nlp": [1, 2, 3]}


def test_anova_known_answer():
    result = one_way_anova(STEPS)
    assert result.df == (2, 6)
    assert result.F == pytest.approx(27.0)
    assert result.p == pytest.approx(1e-3, rel=1e-9)
    assert result.describe() == "F(2, 6) = 27.00, p = 0.0010"


def test_anova_paper_degrees_of_freedom():
    # 18 explanations x 3 methods -> F(2, 51); 100 trials x 3 methods -> F(2, 297).
    groups = {m: [float(i % 5 + k) for i in range(18)] for k, m in enumerate(["a", "b", "c"])}
    assert one_way_anova(groups).df == (2, 51)
    groups = {m: [float(i % 7 + k) for i in range(100)] for k, m in enumerate(["a", "b", "c"])}
    assert one_way_anova(groups).df == (2, 297)


def test_tukey_known_answer():
    # Standard error sqrt(MSW / n) = sqrt(1/3); adjacent groups differ by 3, so
    # q = 5.196, between the studentized-range critical values q(.05; 3, 6) = 4.34 and
    # q(.01; 3, 6) = 6.33. The 95% interval is diff +- 4.339 * sqrt(1/3) = diff +- 2.505.
    pairs = {(p.a, p.b): p for p in tukey_hsd(STEPS)}
    assert set(pairs) == {("nlp", "tree"), ("nlp", "tree-nlp"), ("tree", "tree-nlp")}
    adjacent = pairs[("nlp", "tree")]
    assert adjacent.diff == pytest.approx(3.0)
    assert 0.01 < adjacent.p < 0.05
    assert adjacent.ci[0] == pytest.approx(3.0 - 2.505, abs=0.01)
    assert adjacent.ci[1] == pytest.approx(3.0 + 2.505, abs=0.01)
    far = pairs[("nlp", "tree-nlp")]
    assert far.diff == pytest.approx(6.0)
    assert far.p < 0.001  # q = 10.39


def test_anova_no_difference():
    result = one_way_anova({"a": [1, 2, 3], "b": [1, 2, 3], "c": [3, 2, 1]})
    assert result.F == pytest.approx(0.0)
    assert result.p == pytest.approx(1.0)


def test_degenerate_inputs_have_explicit_answers():
    constant_equal = one_way_anova({"a": [4, 4], "b": [4, 4]})
    assert constant_equal.F is None and constant_equal.p == 1.0
    constant_apart = one_way_anova({"a": [4, 4], "b": [5, 5]})
    assert constant_apart.F == math.inf and constant_apart.p == 0.0
    too_small = one_way_anova({"a": [1], "b": [2, 3]})
    assert too_small.F is None and too_small.p is None
    assert "n/a" in too_small.describe()
    assert tukey_hsd({"a": [1], "b": [2, 3]}) == []
    pairs = tukey_hsd({"a": [4, 4], "b": [5, 5], "c": [4, 4]})
    assert [(p.a, p.b, p.p) for p in pairs] == [("a", "b", 0.0), ("a", "c", 1.0), ("b", "c", 0.0)]


def test_hypotheses_hold_on_the_paper_ordering():
    pairs = tukey_hsd(STEPS)
    assert verdict("H1", pairs).status == "holds"
    assert verdict("H2", pairs).status == "holds"


def test_hypotheses_fail_when_tree_nlp_is_worse_than_tree():
    # tree-nlp between nlp and tree: H1 significantly contradicted, H2 still holds.
    pairs = tukey_hsd({"nlp": [7, 8, 9], "tree": [1, 2, 3], "tree-nlp": [4, 5, 6]})
    h1 = verdict("H1", pairs)
    assert h1.status == "contradicted"
    assert [c.status() for c in h1.comparisons] == ["significant", "reversed (significant)"]
    assert verdict("H2", pairs).status == "holds"


def test_hypotheses_right_direction_but_not_significant():
    pairs = tukey_hsd({"nlp": [1, 5, 9], "tree": [1, 4, 9], "tree-nlp": [0, 4, 8]})
    assert verdict("H1", pairs).status == "not significant"


def test_hypotheses_need_the_three_methods():
    pairs = tukey_hsd({"nlp": [1, 2], "tree": [3, 4]})
    assert verdict("H1", pairs).status == "n/a"


def test_paired_tests():
    from parsec_tui.evaluation.stats import paired_test

    # Wilcoxon signed-rank, n = 6, every difference negative: exact two-sided p = 2 / 2^6.
    t = paired_test("tree-nlp", [1, 2, 3, 4, 5, 6], "tree", [2, 4, 6, 8, 10, 12], "wilcoxon")
    assert t.mean_diff == pytest.approx(-3.5) and t.p == pytest.approx(2 / 64)
    # Paired t on differences -1, -2, -3: t = -2 / (1 / sqrt 3) = -3.464 with 2 df.
    t = paired_test("a", [1, 2, 3], "b", [2, 4, 6], "paired t")
    assert t.p == pytest.approx(0.0742, abs=1e-3)
    assert paired_test("a", [5, 5, 5], "b", [5, 5, 5], "wilcoxon").p == 1.0
    assert paired_test("a", [4, 5, 6], "b", [5, 6, 7], "paired t").p == 0.0
    assert paired_test("a", [4], "b", [5], "paired t").p is None


def test_tukey_interval_matches_scipy_with_unequal_groups():
    import numpy as np
    from scipy import stats as sps

    rng = np.random.default_rng(0)
    groups = {m: rng.normal(mu, 3, size=n) for m, mu, n in (("a", 30, 22), ("b", 15, 20), ("c", 5, 21))}
    reference = sps.tukey_hsd(*groups.values())
    interval = reference.confidence_interval()
    for pair, (i, j) in zip(tukey_hsd(groups), [(0, 1), (0, 2), (1, 2)]):
        assert pair.p == pytest.approx(reference.pvalue[i, j])
        assert pair.ci == pytest.approx((interval.low[i, j], interval.high[i, j]))
