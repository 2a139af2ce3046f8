"""One-way ANOVA and Tukey's HSD over methods, and the paper's two hypotheses.

The paper (Sec. IV-B) compares methods by the mean number of yes/no questions, once
"by explanation" (one value per explanation: its mean over trials, so df = (2, 3n-3) for
n explanations) and once "by skill" (one value per trial: its mean over explanations, so
df = (2, 297) for 100 trials). Degenerate inputs (a group with fewer than two values, or
no spread at all) happen on tiny or deterministic data, so they get an explicit answer
instead of scipy's nan and warnings.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from itertools import combinations

import numpy as np
from scipy import stats as sps

ALPHA = 0.05


@dataclass(frozen=True)
class Anova:
    F: float | None  # None when undefined; math.inf when groups differ with no spread
    df: tuple[int, int]
    p: float | None
    note: str = ""

    def significant(self, alpha: float = ALPHA) -> bool:
        return self.p is not None and self.p < alpha

    def describe(self) -> str:
        """``F(2, 51) = 3.91, p = 0.027`` in the paper's notation."""
        if self.F is None or self.p is None:
            return f"n/a ({self.note})" if self.note else "n/a"
        f_text = "inf" if math.isinf(self.F) else f"{self.F:.2f}"
        return f"F({self.df[0]}, {self.df[1]}) = {f_text}, {format_p(self.p)}"

    def compact(self) -> str:
        """``F(2,51)=3.9 p=.027`` for narrow terminal tables."""
        if self.F is None or self.p is None:
            return "n/a"
        f_text = "inf" if math.isinf(self.F) else f"{self.F:.1f}"
        p_text = "p<.0001" if self.p < 0.0001 else f"p={self.p:.4f}".replace("0.", ".", 1)
        return f"F({self.df[0]},{self.df[1]})={f_text} {p_text}"


@dataclass(frozen=True)
class TukeyPair:
    a: str
    b: str
    mean_a: float
    mean_b: float
    p: float
    ci: tuple[float, float]  # 95% confidence interval of mean_a - mean_b

    @property
    def diff(self) -> float:
        return self.mean_a - self.mean_b

    def significant(self, alpha: float = ALPHA) -> bool:
        return self.p < alpha


def format_p(p: float) -> str:
    if p < 0.0001:
        return "p < 0.0001"
    return f"p = {p:.4f}" if p < 0.01 else f"p = {p:.3f}"


def _clean(groups: Mapping[str, Sequence[float]]) -> dict[str, np.ndarray]:
    return {name: np.asarray(values, dtype=float) for name, values in groups.items()}


def one_way_anova(groups: Mapping[str, Sequence[float]]) -> Anova:
    data = _clean(groups)
    k = len(data)
    n = sum(len(v) for v in data.values())
    df = (k - 1, n - k)
    if k < 2:
        return Anova(None, df, None, "fewer than two methods")
    if any(len(v) < 2 for v in data.values()):
        return Anova(None, df, None, "a method has fewer than two values")
    within = sum(float(((v - v.mean()) ** 2).sum()) for v in data.values())
    means = [float(v.mean()) for v in data.values()]
    if within == 0.0:
        # No spread inside any group: the groups are either identical or certainly different.
        if max(means) == min(means):
            return Anova(None, df, 1.0, "all values equal")
        return Anova(math.inf, df, 0.0, "no spread within methods")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = sps.f_oneway(*data.values())
    return Anova(float(result.statistic), df, float(result.pvalue))


def tukey_hsd(groups: Mapping[str, Sequence[float]]) -> list[TukeyPair]:
    """All method pairs, in the order of ``groups``; empty when the test is undefined."""
    data = _clean(groups)
    names = list(data)
    if len(names) < 2 or any(len(v) < 2 for v in data.values()):
        return []
    means = {name: float(v.mean()) for name, v in data.items()}
    within = sum(float(((v - v.mean()) ** 2).sum()) for v in data.values())
    pairs: list[TukeyPair] = []
    if within == 0.0:
        for a, b in combinations(names, 2):
            d = means[a] - means[b]
            pairs.append(TukeyPair(a, b, means[a], means[b], 1.0 if d == 0 else 0.0, (d, d)))
        return pairs
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = sps.tukey_hsd(*data.values())
    # The interval as scipy's confidence_interval() computes it (Tukey-Kramer), with the
    # critical value cached: its numerical inversion costs ~0.3 s per call.
    k, n_total = len(names), sum(len(v) for v in data.values())
    mse = within / (n_total - k)
    q_crit = _studentized_range_critical(k, n_total - k)
    for i, j in combinations(range(len(names)), 2):
        a, b = names[i], names[j]
        half = q_crit * math.sqrt(mse / 2 * (1 / len(data[a]) + 1 / len(data[b])))
        d = means[a] - means[b]
        pairs.append(TukeyPair(a, b, means[a], means[b], float(result.pvalue[i, j]), (d - half, d + half)))
    return pairs


@lru_cache(maxsize=None)
def _studentized_range_critical(k: int, df: int, confidence: float = 0.95) -> float:
    return float(sps.studentized_range.ppf(confidence, k, df))


# --- hypotheses ---------------------------------------------------------------------

H1_TEXT = "tree-nlp needs fewer questions than nlp and than tree"
H2_TEXT = "tree and tree-nlp both need fewer questions than nlp"
H1_CLAIMS = (("tree-nlp", "nlp"), ("tree-nlp", "tree"))
H2_CLAIMS = (("tree", "nlp"), ("tree-nlp", "nlp"))


@dataclass(frozen=True)
class Comparison:
    """The claim "``lower`` needs fewer questions than ``higher``" against the data."""

    lower: str
    higher: str
    diff: float  # mean(lower) - mean(higher); negative supports the claim
    p: float

    def status(self, alpha: float = ALPHA) -> str:
        if self.diff < 0:
            return "significant" if self.p < alpha else "not significant"
        return "reversed (significant)" if self.p < alpha and self.diff > 0 else "reversed"


@dataclass(frozen=True)
class Verdict:
    hypothesis: str
    status: str  # "holds" | "not significant" | "does not hold" | "contradicted" | "n/a"
    comparisons: list[Comparison] = field(default_factory=list)

    @property
    def holds(self) -> bool:
        return self.status == "holds"

    def describe(self) -> str:
        if self.status == "n/a":
            return "n/a (needs nlp, tree and tree-nlp with at least two values each)"
        parts = [
            f"{c.lower} vs {c.higher}: {c.diff:+.1f} questions, {format_p(c.p)}" for c in self.comparisons
        ]
        return f"{self.status}: " + "; ".join(parts)


def verdict(hypothesis: str, pairs: Sequence[TukeyPair], alpha: float = ALPHA) -> Verdict:
    """Judge H1 or H2 from the Tukey pairs: every claimed difference significant = holds;
    all in the claimed direction but some not significant = "not significant"; any
    significantly reversed = "contradicted"; otherwise "does not hold"."""
    claims = {"H1": H1_CLAIMS, "H2": H2_CLAIMS}[hypothesis]
    by_pair = {}
    for pair in pairs:
        by_pair[(pair.a, pair.b)] = (pair.diff, pair.p)
        by_pair[(pair.b, pair.a)] = (-pair.diff, pair.p)
    if any(claim not in by_pair for claim in claims):
        return Verdict(hypothesis, "n/a")
    comparisons = [Comparison(lo, hi, *by_pair[(lo, hi)]) for lo, hi in claims]
    statuses = [c.status(alpha) for c in comparisons]
    if all(s == "significant" for s in statuses):
        status = "holds"
    elif any(s == "reversed (significant)" for s in statuses):
        status = "contradicted"
    elif all(c.diff < 0 for c in comparisons):
        status = "not significant"
    else:
        status = "does not hold"
    return Verdict(hypothesis, status, comparisons)


# --- supplementary: paired comparisons ------------------------------------------------
# Every method sees the same explanations and the same trial seeds, so the data are
# paired; Tukey's HSD ignores that and pools one variance over all methods (nlp's long
# tail then hides differences between the two tree methods). The report shows these
# paired tests beside the paper's analysis; the verdicts stay with ANOVA + Tukey.


@dataclass(frozen=True)
class PairedTest:
    a: str
    b: str
    mean_diff: float  # mean(a - b)
    p: float | None
    test: str  # "wilcoxon" (by explanation) | "paired t" (by skill)
    n: int


def paired_test(a_name: str, a: Sequence[float], b_name: str, b: Sequence[float], test: str) -> PairedTest:
    x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    d = x - y
    n = len(d)
    if n < 2:
        return PairedTest(a_name, b_name, float(d.mean()) if n else 0.0, None, test, n)
    if np.all(d == d[0]):
        # Constant difference: no spread to test against; identical or certainly apart.
        return PairedTest(a_name, b_name, float(d[0]), 1.0 if d[0] == 0 else 0.0, test, n)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if test == "wilcoxon":
            p = float(sps.wilcoxon(x, y, zero_method="wilcox").pvalue) if np.any(d != 0) else 1.0
        else:
            p = float(sps.ttest_rel(x, y).pvalue)
    return PairedTest(a_name, b_name, float(d.mean()), p, test, n)
