"""``initial_guess.passive``: a named start for a passive element's variables, in every guess kind.

A clutch declares ``engaged`` (c = 1) and ``free`` (c = 0) (:attr:`cto.passive.clutch.Clutch.guesses`);
the value holds over every interval of the start vector, over what the kind itself gives (a
result's engagements). Bad entries are refused in tests/data/invalid/ (guess_passive_*).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from test_clutch import N_RELEASE, X_RELEASE, cart, joint_clutch

from cto.errors import SpecError
from cto.io import write_record
from cto.pipeline import plan
from cto.problem import load
from cto.transcription import transcribe


def start(tmp_path: Path, data: dict[str, Any], name: str = "guess.yaml") -> dict[str, np.ndarray]:
    """The physical blocks of the NLP's start vector x0."""
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    nlp = transcribe(load(path))
    return nlp.layout.unpack(nlp.x0)


@pytest.mark.parametrize(("state", "value"), [("engaged", 1.0), ("free", 0.0), (None, 0.0)])
def test_an_interpolated_guess_starts_the_engagement_where_the_file_says(
    tmp_path: Path, state: str | None, value: float
) -> None:
    """N = 6 intervals, c = 1 (engaged) or 0 (free) over each; left out, the variable's default 0."""
    data = cart(joint_clutch(None), X_RELEASE, 0.0, 6)
    data["initial_guess"] = {"kind": "interpolate", **({} if state is None else {"passive": {"knee": state}})}
    np.testing.assert_array_equal(start(tmp_path, data)["knee.engagement"], np.full((1, 6), value))


def test_a_result_guess_takes_the_named_start_over_the_results_engagements(tmp_path: Path) -> None:
    """A plan that keeps the clutch engaged (from rest at 0.2 to 0 in 0.31 s, c = 1 throughout) as a ``result``
    guess starts c at 1; with ``passive: {knee: free}`` at 0, its states unchanged."""
    path = tmp_path / "release.yaml"
    data = cart(joint_clutch(None), X_RELEASE, 0.0, N_RELEASE, {"q": {"x": 0.0}})
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    p = plan(path)
    assert p.result.status == "solved"
    np.testing.assert_allclose(p.result.extras["knee.engagement"], 1.0, atol=1e-9)
    write_record(tmp_path / "release.mcap", p.record())
    data["initial_guess"] = {"kind": "result", "file": "release.mcap"}
    as_planned = start(tmp_path, data)
    np.testing.assert_allclose(as_planned["knee.engagement"], 1.0, atol=1e-9)
    data["initial_guess"]["passive"] = {"knee": "free"}
    freed = start(tmp_path, data)
    np.testing.assert_array_equal(freed["knee.engagement"], np.zeros((1, N_RELEASE)))
    np.testing.assert_array_equal(freed["q"], as_planned["q"])


def test_a_named_guess_is_checked_against_the_element(tmp_path: Path) -> None:
    data = cart(joint_clutch(None), X_RELEASE, 0.0, 6)
    data["initial_guess"] = {"kind": "interpolate", "passive": {"knee": "half"}}
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(SpecError) as e:
        load(path)
    assert e.value.key_path == "initial_guess.passive.knee"
    assert e.value.message == "must be one of free, engaged (the guesses of a clutch), got 'half'"
