"""The Monte-Carlo study's result: a read-only mapping that goes to JSON and back.

:func:`unsteady_ss.paper.experiment.monte_carlo` returns a
:class:`MonteCarloResult`. It reads like the dict it replaces (keys
``(case, input_kind)`` -> parameter -> row, and ``"failed"``), and
``to_dict`` / ``from_dict`` / ``save`` / ``load`` give it a strict-JSON
form (keys ``"case/input_kind"``, non-finite numbers tagged), so a study
can be stored and read back unchanged (issue 11, item 8).
"""

from __future__ import annotations

from collections.abc import Mapping

from .._frozen import ReadOnlyDict
from ..identification import (
    check_format,
    from_json_ready,
    load_json,
    save_json,
    to_json_ready,
)

__all__ = ["MONTE_CARLO_FORMAT", "MonteCarloResult"]

#: Format tag of the JSON form (checked by :meth:`MonteCarloResult.from_dict`).
MONTE_CARLO_FORMAT = "unsteady_ss.monte_carlo/1"
#: The fields of each parameter row.
ROW_FIELDS = ("true", "mean", "bias", "sample_std", "mean_cr_std", "n")


def _is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _is_count(value):
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def _check_row(where, row):
    """Refuse a row read back whose fields are not those written (numbers; ``n`` a count)."""
    if not isinstance(row, Mapping) or set(row) != set(ROW_FIELDS):
        fields = sorted(row) if isinstance(row, Mapping) else type(row).__name__
        raise ValueError(f"data: the row {where} has the fields {fields}; "
                         f"expected {sorted(ROW_FIELDS)}")
    for field in ROW_FIELDS:
        ok = _is_count(row[field]) if field == "n" else _is_number(row[field])
        if not ok:
            expected = "an integer >= 0" if field == "n" else "a number"
            raise ValueError(f"data: {where}.{field} must be {expected}; got {row[field]!r}")


def _failed_run(index, entry):
    """``(case, input_kind, seed)`` of the entry `index` of ``data["failed"]``, checked."""
    if (not isinstance(entry, Mapping) or set(entry) != {"case", "input_kind", "seed"}
            or not all(isinstance(entry[k], str) and entry[k] for k in ("case", "input_kind"))
            or not _is_count(entry["seed"])):
        raise ValueError(f"data['failed'][{index}] must be {{'case': str, 'input_kind': str, "
                         f"'seed': integer >= 0}}; got {entry!r}")
    return entry["case"], entry["input_kind"], entry["seed"]


class MonteCarloResult(Mapping):
    """Bias against scatter of the estimates over noise seeds, per case and input.

    Parameters
    ----------
    rows : dict
        ``(case, input_kind)`` -> parameter -> ``{"true", "mean", "bias",
        "sample_std", "mean_cr_std", "n"}``.
    failed : sequence of (str, str, int)
        The ``(case, input_kind, seed)`` runs that did not converge.

    Notes
    -----
    As a mapping its keys are the ``(case, input_kind)`` pairs and
    ``"failed"`` (the list of failed runs), as the plain dict of earlier
    versions had them. Two results are equal when their JSON forms are
    (so a non-finite number equals itself, as it reads back).
    """

    def __init__(self, rows, failed):
        for key in rows:
            if (not isinstance(key, tuple) or len(key) != 2
                    or not all(isinstance(part, str) and part and "/" not in part
                               for part in key)):  # the JSON key is "case/input_kind"
                raise ValueError(f"rows: keys must be (case, input_kind) pairs of names "
                                 f"without '/'; got {key!r}")
        self._rows = ReadOnlyDict({(str(c), str(k)): ReadOnlyDict(
            {p: ReadOnlyDict(r) for p, r in params.items()}) for (c, k), params in rows.items()})
        self._failed = tuple((str(c), str(k), int(s)) for c, k, s in failed)

    def __getitem__(self, key):
        if key == "failed":
            return list(self._failed)
        return self._rows[key]

    def __iter__(self):
        yield "failed"
        yield from self._rows

    def __len__(self):
        return len(self._rows) + 1

    def __eq__(self, other):
        if isinstance(other, MonteCarloResult):  # nan == nan here: a row of n = 0 is nan
            return self.to_dict() == other.to_dict()
        return super().__eq__(other)

    __hash__ = None

    def __repr__(self):
        return f"MonteCarloResult({list(self._rows)}, failed={len(self._failed)})"

    def to_dict(self):
        """The strict-JSON form (what :meth:`save` writes).

        Returns
        -------
        dict
            ``{"format", "cases": {"case/input_kind": {param: row}}, "failed":
            [{"case", "input_kind", "seed"}]}``; non-finite numbers tagged
            as :func:`unsteady_ss.identification.to_json_ready` does.
        """
        cases = {f"{c}/{k}": {p: dict(r) for p, r in params.items()}
                 for (c, k), params in self._rows.items()}
        failed = [{"case": c, "input_kind": k, "seed": s} for c, k, s in self._failed]
        return {"format": MONTE_CARLO_FORMAT, "cases": to_json_ready(cases), "failed": failed}

    @classmethod
    def from_dict(cls, data):
        """The result from :meth:`to_dict`'s form.

        Parameters
        ----------
        data : dict
            As :meth:`to_dict` returns it (or ``json.load`` reads it).

        Returns
        -------
        MonteCarloResult
        """
        check_format(data, MONTE_CARLO_FORMAT, cls.__name__)
        for part, kind in (("cases", Mapping), ("failed", list)):
            if not isinstance(data.get(part), kind):
                raise ValueError(f"data[{part!r}] must be a {'dict' if kind is Mapping else 'list'}"
                                 f"; got {type(data.get(part)).__name__}")
        rows = {}
        for key, params in from_json_ready(data["cases"]).items():
            parts = key.split("/")
            if len(parts) != 2 or not all(parts):
                raise ValueError(f"data: the key {key!r} must be 'case/input_kind'")
            if not isinstance(params, Mapping):
                raise ValueError(f"data: {key} must map parameters to rows; got "
                                 f"{type(params).__name__}")
            for name, row in params.items():
                _check_row(f"{key}/{name}", row)
            rows[tuple(parts)] = params
        return cls(rows, [_failed_run(i, f) for i, f in enumerate(data["failed"])])

    def save(self, path):
        """Write the result as JSON to `path`, whole or not at all.

        Parameters
        ----------
        path : str or os.PathLike
            The file to write.
        """
        save_json(path, self.to_dict())

    @classmethod
    def load(cls, path):
        """Read a result written by :meth:`save`.

        Parameters
        ----------
        path : str or os.PathLike
            The file to read.

        Returns
        -------
        MonteCarloResult
        """
        return cls.from_dict(load_json(path))
