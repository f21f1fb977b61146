"""Grouping of run records: the algorithms' order and labels, groups by task, protocol and α,
the best run per case, and the cases common to several algorithms."""

from dataclasses import dataclass
from typing import Dict, Iterable, List, Optional, Sequence, Tuple

from .records import ALGORITHM_LABELS, ALGORITHM_ORDER, PROTOCOLS, Case, Run


def order_algorithms(names: Iterable[str]) -> List[str]:
    names = set(names)
    known = [a for a in ALGORITHM_ORDER if a in names]
    return known + sorted(names - set(ALGORITHM_ORDER))


def label(algorithm: str) -> str:
    return ALGORITHM_LABELS.get(algorithm, algorithm)


@dataclass(frozen=True)
class GroupKey:
    task: str
    protocol: str
    alpha: Optional[float]  # None: the protocol uses a single alpha

    def prefix(self) -> str:
        text = f"{self.task}_{self.protocol}"
        if self.alpha is not None:
            text += f"_alpha{self.alpha:g}"
        return text

    def title(self) -> str:
        text = f"{self.task} / {self.protocol}"
        if self.alpha is not None:
            text += f" / alpha = {self.alpha:g}"
        return text


def split_groups(runs: Sequence[Run]) -> Dict[GroupKey, List[Run]]:
    """Groups runs by (task, protocol, alpha).

    alpha is part of the key for alpha_sweep, and for any other protocol whose
    runs use more than one alpha; otherwise it is None.
    """
    by_tp: Dict[Tuple[str, str], List[Run]] = {}
    for r in runs:
        by_tp.setdefault((r.task, r.protocol), []).append(r)
    groups: Dict[GroupKey, List[Run]] = {}
    for (task, protocol), rs in sorted(by_tp.items(), key=lambda kv: (kv[0][0], PROTOCOLS.index(kv[0][1]))):
        alphas = sorted({r.alpha for r in rs})
        if protocol == "alpha_sweep" or len(alphas) > 1:
            for a in alphas:
                groups[GroupKey(task, protocol, a)] = [r for r in rs if r.alpha == a]
        else:
            groups[GroupKey(task, protocol, None)] = list(rs)
    return groups


def _better(a: Run, b: Run) -> bool:
    """True when run a is a better record of a case than run b."""
    if a.success != b.success:
        return a.success
    if a.success and a.cost_total != b.cost_total:
        return a.cost_total < b.cost_total
    return a.line < b.line


def best_per_case(runs: Sequence[Run]) -> Dict[str, Dict[Case, Run]]:
    """algorithm -> case -> the best run (successful with the lowest total cost,
    else the first failure). Normally there is one run per case and algorithm."""
    out: Dict[str, Dict[Case, Run]] = {}
    for r in runs:
        per = out.setdefault(r.algorithm, {})
        cur = per.get(r.case)
        if cur is None or _better(r, cur):
            per[r.case] = r
    return out


def repeated_cases(runs: Sequence[Run]) -> int:
    """How many runs are reduced away by best_per_case."""
    best = best_per_case(runs)
    return len(runs) - sum(len(v) for v in best.values())


def common_successes(best: Dict[str, Dict[Case, Run]], algorithms: Sequence[str]) -> List[Case]:
    """Cases (sorted) where every one of the algorithms has a successful run."""
    cases = None
    for a in algorithms:
        ok = {c for c, r in best.get(a, {}).items() if r.success}
        cases = ok if cases is None else cases & ok
    return sorted(cases or [])


def common_cases(best: Dict[str, Dict[Case, Run]], algorithms: Sequence[str]) -> List[Case]:
    """Cases (sorted) where every one of the algorithms has a run."""
    cases = None
    for a in algorithms:
        have = set(best.get(a, {}))
        cases = have if cases is None else cases & have
    return sorted(cases or [])
